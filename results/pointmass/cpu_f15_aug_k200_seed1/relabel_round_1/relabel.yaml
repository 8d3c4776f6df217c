round: 1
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
teacher_checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 1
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
tr_score: 0.965183369644154
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9725853304284677
  10: 0.9714233841684808
  50: 0.9674836601307114
  100: 0.9661092955700581
  200: 0.965183369644126
embed_seconds: 1.999068414
knn_seconds: 0.35046265
seconds: 5.052162713
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
created: 2026-12-22T11:09:17Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
