round: 3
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
teacher_checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_2/ckpt_008000
teacher_step: 8000
seed: 2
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
tr_score: 0.8959513435003631
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9021423384168482
  10: 0.895951343500356
  50: 0.8923819898329561
  100: 0.8918228031953347
  200: 0.8924900145243141
embed_seconds: 2.238353703
knn_seconds: 0.426968025
seconds: 2.712087655
git_commit: bb9da307abf27e5af4ad5dfef2800a63956bd885
created: 2026-12-18T05:03:34Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
