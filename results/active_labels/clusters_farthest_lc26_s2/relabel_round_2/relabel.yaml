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
  seed: 4
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/clusters_farthest_lc26_s2/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 3
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 226
num_pairs: 226
num_covered: 226
num_pseudo_labelled: 2062
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.8152279340446169
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9292035398230089
  10: 0.9159292035398228
  50: 0.8379646017699108
  100: 0.7061504424778772
  200: 0.3674999999999989
embed_seconds: 0.400885067
knn_seconds: 0.007056677
seconds: 0.95431228
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:50:02Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
