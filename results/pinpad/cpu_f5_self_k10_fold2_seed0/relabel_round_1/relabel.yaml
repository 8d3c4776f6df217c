round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold2_seed0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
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
  1: 0.7601809954751131
  10: 0.7043891402714938
  50: 0.5959185520362013
  100: 0.44028506787330207
  200: 0.2764230769230766
embed_seconds: 0.187830721
knn_seconds: 0.099976561
seconds: 0.305888564
git_commit: a90eea6e1e18a9db5631bd4eca5b91a52aa01481
created: 2026-12-24T06:02:52Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
