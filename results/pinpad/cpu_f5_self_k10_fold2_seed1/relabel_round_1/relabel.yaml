round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  threads: 2
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold2_seed1/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 2210
num_covered: 2210
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7180995475113122
  10: 0.625429864253395
  50: 0.49918552036199015
  100: 0.3751674208144795
  200: 0.24620361990950201
embed_seconds: 0.136632311
knn_seconds: 0.071355511
seconds: 0.22817431
git_commit: 6e98ff3843f4dda36a4e17d24eea7327bc242d0a
created: 2026-12-24T06:15:18Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
