round: 2
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 104
  seed: 2
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/clusters_farthest_lc104_s0/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1848
num_pairs: 1848
num_covered: 1848
num_pseudo_labelled: 440
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.9704545454545455
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9805194805194806
  10: 0.9659090909090912
  50: 0.9189935064935107
  100: 0.7033279220779209
  200: 0.3695156926406944
embed_seconds: 0.56874474
knn_seconds: 0.098636862
seconds: 1.233442495
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:55:28Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
