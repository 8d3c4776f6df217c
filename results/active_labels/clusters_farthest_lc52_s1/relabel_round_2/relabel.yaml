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
  seed: 3
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1060
num_pairs: 1060
num_covered: 1060
num_pseudo_labelled: 1228
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.8884364820846905
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9792452830188679
  10: 0.9604716981132069
  50: 0.8687547169811343
  100: 0.6257169811320782
  200: 0.3434575471698118
embed_seconds: 0.319227735
knn_seconds: 0.05354595
seconds: 0.455305481
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:10:45Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
