round: 3
k: 50
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 275400
num_covered: 5508
tr_score: 0.9878322440087146
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9887436456063907
  10: 0.9891975308641966
  50: 0.9878322440087087
  100: 0.9874891067538045
  200: 0.9871604938271525
embed_seconds: 1.628628121
knn_seconds: 0.33675482
seconds: 2.029858635
git_commit: c5d1e9b1d42a83fd29b4608f66aa1ae6ff234950
created: 2026-12-22T09:01:34Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
