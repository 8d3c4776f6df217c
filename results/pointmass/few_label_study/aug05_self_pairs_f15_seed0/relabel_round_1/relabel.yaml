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
teacher_checkpoint: /work/main/data/exp/pm15_aug05self_s0/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_fingerprint: a9ad4a38e0fb0313
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 5508
num_covered: 5508
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8543936092955701
  10: 0.8378721859114012
  50: 0.828177196804653
  100: 0.8235185185185093
  200: 0.8190777051561254
embed_seconds: 2.469542261
knn_seconds: 0.473848888
seconds: 2.991338617
git_commit: 7f482dad11a35eeb0eecb035cfb019c9011a17df
created: 2026-12-17T16:44:40Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
