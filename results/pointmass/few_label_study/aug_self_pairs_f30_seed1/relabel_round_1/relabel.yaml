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
teacher_checkpoint: /work/main/data/exp/pm30_augself_s1/teacher/ckpt_008000
teacher_step: 8000
seed: 1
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
  1: 0.8485449735449735
  10: 0.8415784832451637
  50: 0.8356922398589245
  100: 0.8326499118165698
  200: 0.8284766313932989
embed_seconds: 3.81233359
knn_seconds: 0.601348901
seconds: 4.501529209
git_commit: ba61a37e5a17be506dd7ef85589f2a4997347ab9-dirty
created: 2026-12-17T17:29:04Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
