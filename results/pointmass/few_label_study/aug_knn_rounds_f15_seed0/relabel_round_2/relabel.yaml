round: 2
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
teacher_checkpoint: /work/main/data/exp/pm15_aug_rounds_s0/student_1/ckpt_008000
teacher_step: 8000
seed: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_fingerprint: 9ba608f1d94189dc
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.6547930283224401
pseudo_task_accuracy: -1
tr_scores:
  1: 0.6884531590413944
  10: 0.6547930283224423
  50: 0.6359586056644866
  100: 0.6255355846042122
  200: 0.6121441539578752
embed_seconds: 3.671369524
knn_seconds: 0.624088188
seconds: 7.225314921
git_commit: 64e20d5e981e255bac445e4892c42f78366a9e77
created: 2026-12-17T09:52:16Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
