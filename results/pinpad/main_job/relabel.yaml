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
teacher_checkpoint: /work/main/data/mj40/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/mj40/demos
dataset_fingerprint: 96ddf497a46c809e
labels_fingerprint: 96ddf497a46c809e
labelled_fraction: 0.15
num_demos: 1044
num_labelled: 145
num_unlabelled: 899
pool_size: 899
num_pairs: 899
num_covered: 899
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7063403781979978
  10: 0.5975528364849835
  50: 0.31441601779755235
  100: 0.1955951056729697
  200: 0.11898220244716348
embed_seconds: 0.153801418
knn_seconds: 0.02908597
seconds: 0.19970289
git_commit: a8599999f1b1b5daf952496f4a10a36b5f452897-dirty
created: 2026-12-17T05:05:44Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
