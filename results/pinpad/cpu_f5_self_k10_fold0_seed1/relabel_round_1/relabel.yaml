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
teacher_checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold0_seed1/pipeline/teacher/ckpt_003000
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
  1: 0.7276018099547511
  10: 0.6387782805429878
  50: 0.526343891402714
  100: 0.39045701357466034
  200: 0.2539411764705886
embed_seconds: 0.136203368
knn_seconds: 0.076788559
seconds: 0.235429042
git_commit: 3f6faa6c573fd442c1fb593822b40bf8cc58724d
created: 2026-12-24T06:08:50Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
