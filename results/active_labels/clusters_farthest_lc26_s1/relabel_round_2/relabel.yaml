round: 2
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 26
  seed: 3
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/clusters_farthest_lc26_s1/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 532
num_pairs: 532
num_covered: 532
num_pseudo_labelled: 1756
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.7015945330296127
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.981203007518797
  10: 0.9571428571428569
  50: 0.8746616541353381
  100: 0.664511278195488
  200: 0.3447650375939822
embed_seconds: 0.288858396
knn_seconds: 0.020535315
seconds: 0.936351924
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:43:29Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
