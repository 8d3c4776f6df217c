round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/teacher/ckpt_008000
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
num_pairs: 55080
num_covered: 5508
tr_score: 0.8378721859114016
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8543936092955701
  10: 0.8378721859114012
  50: 0.828177196804653
  100: 0.8235185185185093
  200: 0.8190777051561254
embed_seconds: 2.31592081
knn_seconds: 0.453925538
seconds: 4.77226185
git_commit: bb9da307abf27e5af4ad5dfef2800a63956bd885
created: 2026-12-18T05:03:31Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
