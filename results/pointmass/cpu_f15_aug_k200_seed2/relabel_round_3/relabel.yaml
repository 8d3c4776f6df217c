round: 3
k: 200
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 4
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 1101600
num_covered: 5508
tr_score: 0.9792474582425563
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9847494553376906
  10: 0.9817356572258511
  50: 0.9796114742193097
  100: 0.9791049382715873
  200: 0.9792474582425339
embed_seconds: 1.310333201
knn_seconds: 0.358722222
seconds: 1.799814565
git_commit: 6b9b2060cd133500c1703ae0e1b0b3f91b69d23c
created: 2026-12-22T12:59:05Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
