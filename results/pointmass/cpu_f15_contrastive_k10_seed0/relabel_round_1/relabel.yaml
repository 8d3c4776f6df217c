round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_fingerprint: 9ba608f1d94189dc
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
tr_score: 0.17505446623093682
tr_scores:
  1: 0.1830065359477124
  10: 0.17505446623094303
  50: 0.1696913580246896
  100: 0.1664179375453878
  200: 0.16294480755265
embed_seconds: 1.7877137
knn_seconds: 0.467030824
seconds: 2.305381535
git_commit: 3453d21499604be3866272811ed19b385cd79933
created: 2026-12-17T02:28:01Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
