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
  seed: 4
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/random_lc52_s2/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 3
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 919
num_pairs: 919
num_covered: 919
num_pseudo_labelled: 1369
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.9130752373995618
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9793253536452666
  10: 0.9626768226332965
  50: 0.9043090315560388
  100: 0.6912078346028283
  200: 0.3632535364526658
embed_seconds: 0.189543534
knn_seconds: 0.019715506
seconds: 0.255624978
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:14:23Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
