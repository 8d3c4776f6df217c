round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  threads: 2
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /tmp/mj_fresh/pinpad/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /tmp/mj_fresh/pinpad/demos
dataset_fingerprint: c5933088102b4df9
labels_fingerprint: c5933088102b4df9
labelled_fraction: 0.15
num_demos: 1044
num_labelled: 145
num_unlabelled: 899
pool_size: 899
num_pairs: 899
num_covered: 899
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.6952169076751946
  10: 0.6120133481646272
  50: 0.3144827586206897
  100: 0.19577308120133463
  200: 0.11827586206896555
embed_seconds: 0.066802645
knn_seconds: 0.020971015
seconds: 0.11978569
git_commit: b81ed23d9e400027295f1cc784b9bcad17fd5fde
created: 2026-12-24T03:32:00Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
