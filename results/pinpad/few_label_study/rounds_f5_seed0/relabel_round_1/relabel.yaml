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
teacher_checkpoint: /work/main/data/exp/pp5_rounds_s0/teacher/ckpt_003000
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
num_pairs: 22100
num_covered: 2210
tr_score: 0.6215384615384615
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7009049773755656
  10: 0.6215384615384613
  50: 0.4977285067873295
  100: 0.36339819004524776
  200: 0.2385678733031676
embed_seconds: 0.619797632
knn_seconds: 0.177309739
seconds: 0.834046097
git_commit: a8599999f1b1b5daf952496f4a10a36b5f452897-dirty
created: 2026-12-17T05:14:00Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
