round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher/ckpt_004000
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
tr_score: 0.5606027596223675
tr_scores:
  1: 0.5731663035584604
  10: 0.5606027596223667
  50: 0.5449673202614456
  100: 0.534974582425564
  200: 0.524500726216412
embed_seconds: 3.095832008
knn_seconds: 0.520959405
seconds: 3.671114778
git_commit: dbf4e8d92bbd17a145cd0a090a5d582371963d14
created: 2026-12-13T22:44:51Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
