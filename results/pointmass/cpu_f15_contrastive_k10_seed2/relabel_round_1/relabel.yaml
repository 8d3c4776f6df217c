round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/teacher/ckpt_004000
teacher_step: 4000
seed: 2
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_fingerprint: c2d0cea0c0d04d97
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
tr_score: 0.3374001452432825
tr_scores:
  1: 0.35185185185185186
  10: 0.33740014524327894
  50: 0.3219026870007229
  100: 0.3152287581699298
  200: 0.3043382352941173
embed_seconds: 3.192037199
knn_seconds: 0.417741523
seconds: 3.675470768
git_commit: 0aaed999854fd9c363a8096a9a02800c57813ed6
created: 2026-12-14T04:39:35Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
