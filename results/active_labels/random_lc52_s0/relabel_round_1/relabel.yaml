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
teacher_checkpoint: /work/al/runs/random_lc52_s0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 2288
num_pairs: 2288
num_covered: 2288
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.22683566433566432
  10: 0.14763986013986083
  50: 0.11602272727272783
  100: 0.1046459790209796
  200: 0.09020323426573432
embed_seconds: 0.513239401
knn_seconds: 0.330351852
seconds: 0.88738136
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T01:47:56Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
