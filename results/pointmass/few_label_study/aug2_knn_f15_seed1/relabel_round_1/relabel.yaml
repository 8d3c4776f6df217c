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
teacher_checkpoint: /work/main/data/exp/pm15_aug2knn_s1/teacher/ckpt_008000
teacher_step: 8000
seed: 1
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
tr_score: 0.7523057371096586
pseudo_task_accuracy: -1
tr_scores:
  1: 0.785039941902687
  10: 0.7523057371096719
  50: 0.7258278867102576
  100: 0.7095697167755998
  200: 0.6862372912127794
embed_seconds: 2.096951204
knn_seconds: 0.431131883
seconds: 2.575599269
git_commit: 02fbe99e5a53574fb3a020e53d68ca8ab4d302e5
created: 2026-12-17T22:48:04Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
