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
teacher_checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s0/teacher/ckpt_008000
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
tr_score: 0.9705882352941176
pseudo_task_accuracy: -1
tr_scores:
  1: 0.976397966594045
  10: 0.9705882352941145
  50: 0.9659694989106583
  100: 0.9635893246187134
  200: 0.9616548656499353
embed_seconds: 3.012531324
knn_seconds: 0.438340001
seconds: 5.377017039
git_commit: 7958a72ab4907e09e308a2429b5b8351f31a4fba
created: 2026-12-18T08:22:39Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
