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
teacher_checkpoint: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 2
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
tr_score: 0.976873897707231
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9788359788359788
  10: 0.9768738977072325
  50: 0.975674603174605
  100: 0.9746053791886892
  200: 0.9733256172839125
embed_seconds: 5.6512505
knn_seconds: 0.778130927
seconds: 6.552447424
git_commit: 637d3cf9e5a9423fa2f05970897757bc04fdae18
created: 2026-12-22T01:27:44Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
