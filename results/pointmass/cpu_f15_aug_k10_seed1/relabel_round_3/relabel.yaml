round: 3
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k10_seed1/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.9751815541031227
pseudo_task_accuracy: -1
tr_scores:
  1: 0.976397966594045
  10: 0.9751815541031195
  50: 0.973395061728382
  100: 0.9731408859839885
  200: 0.9732225853303914
embed_seconds: 1.377454296
knn_seconds: 0.363485993
seconds: 1.779696496
git_commit: c5d1e9b1d42a83fd29b4608f66aa1ae6ff234950
created: 2026-12-22T08:28:48Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
