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
teacher_checkpoint: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 3
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1095
num_pairs: 1095
num_covered: 1095
num_pseudo_labelled: 1193
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.9882648784576697
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9744292237442922
  10: 0.9683105022831052
  50: 0.9131506849315031
  100: 0.6723378995433792
  200: 0.3468995433789953
embed_seconds: 0.43427835
knn_seconds: 0.074056939
seconds: 0.63782537
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:26:46Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
