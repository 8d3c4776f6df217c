round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher/ckpt_004000
teacher_step: 4000
seed: 0
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_fingerprint: c2d0cea0c0d04d97
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
tr_score: 0.3304103122730574
tr_scores:
  1: 0.34458968772694265
  10: 0.3304103122730558
  50: 0.3226978939724007
  100: 0.31565722585330197
  200: 0.3042356572258528
embed_seconds: 4.814747269
knn_seconds: 0.687019981
seconds: 5.574047153
git_commit: 2f73a85f08c6d15e99505bac7a1a2215b9b7e2ed
created: 2026-12-14T00:25:59Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
