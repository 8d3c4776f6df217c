round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/exp/pm30_augself_s2/teacher/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_fingerprint: a9ad4a38e0fb0313
labelled_fraction: 0.3
num_demos: 6480
num_labelled: 1944
num_unlabelled: 4536
pool_size: 4536
num_pairs: 4536
num_covered: 4536
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8988095238095238
  10: 0.8883377425044207
  50: 0.8833818342151818
  100: 0.8802160493826938
  200: 0.8774261463844786
embed_seconds: 3.278161018
knn_seconds: 0.562602082
seconds: 3.882840526
git_commit: 5c814f2a4bdb002bdb9fc805af1badad468ff0c8
created: 2026-12-17T19:20:21Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
