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
teacher_checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed2/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 2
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
  1: 0.56289592760181
  10: 0.47552036199095077
  50: 0.36847058823529344
  100: 0.28337104072398195
  200: 0.198622171945701
embed_seconds: 0.13707504
knn_seconds: 0.07971994
seconds: 0.239988763
git_commit: 1083139635336205b025be8ea5c7acf9cb9ea69b
created: 2026-12-24T06:21:07Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
