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
teacher_checkpoint: /work/main/data/repro_ppA/pinpad/cpu_f5_self_k10_seed0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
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
  1: 0.7009049773755656
  10: 0.6215384615384613
  50: 0.4977285067873295
  100: 0.36339819004524776
  200: 0.2385678733031676
embed_seconds: 0.389195493
knn_seconds: 0.11569301
seconds: 0.52600002
git_commit: 059a7f5bf44faf5c9b71a256cfe1eab5d6ed7765-dirty
created: 2026-12-17T05:26:21Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
