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
  seed: 3
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/clusters_farthest_lc104_s1/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1728
num_pairs: 1728
num_covered: 1728
num_pseudo_labelled: 560
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.9196428571428571
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9751157407407407
  10: 0.9585069444444442
  50: 0.8833564814814865
  100: 0.6487731481481446
  200: 0.3535069444444411
embed_seconds: 0.273075533
knn_seconds: 0.134914543
seconds: 1.030596086
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T03:00:52Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
