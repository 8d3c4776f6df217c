round: 2
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 52
  seed: 2
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/random_lc52_s0/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1157
num_pairs: 1157
num_covered: 1157
num_pseudo_labelled: 1131
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.9027409372236959
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9723422644770959
  10: 0.9617977528089882
  50: 0.9089196197061361
  100: 0.6661538461538522
  200: 0.34181503889369363
embed_seconds: 0.283172737
knn_seconds: 0.038591895
seconds: 0.373320124
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T01:52:07Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
