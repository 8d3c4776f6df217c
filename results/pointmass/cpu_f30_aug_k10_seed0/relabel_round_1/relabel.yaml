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
teacher_checkpoint: /work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.3
num_demos: 6480
num_labelled: 1944
num_unlabelled: 4536
pool_size: 4536
num_pairs: 45360
num_covered: 4536
tr_score: 0.9749779541446209
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9799382716049383
  10: 0.9749779541446231
  50: 0.9721913580246917
  100: 0.9709854497354283
  200: 0.9701466049382433
embed_seconds: 5.478084773
knn_seconds: 0.785178049
seconds: 6.392618931
git_commit: 637d3cf9e5a9423fa2f05970897757bc04fdae18
created: 2026-12-22T01:06:29Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
