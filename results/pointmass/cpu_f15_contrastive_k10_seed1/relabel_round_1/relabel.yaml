round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/pipeline/teacher/ckpt_004000
teacher_step: 4000
seed: 1
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_fingerprint: c2d0cea0c0d04d97
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
tr_score: 0.3507262164124909
tr_scores:
  1: 0.3522149600580973
  10: 0.35072621641248924
  50: 0.33981844589687543
  100: 0.3341376180101655
  200: 0.3254348220769797
embed_seconds: 3.820605974
knn_seconds: 0.464281411
seconds: 4.361959235
git_commit: 0aaed999854fd9c363a8096a9a02800c57813ed6
created: 2026-12-14T04:39:43Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
