round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 2
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/mj40_knn/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/mj40_knn/demos
dataset_fingerprint: 0c3c3bc4f87e53b3
labels_fingerprint: 0c3c3bc4f87e53b3
labelled_fraction: 0.15
num_demos: 1044
num_labelled: 145
num_unlabelled: 899
pool_size: 899
num_pairs: 8990
num_covered: 899
tr_score: 0.5975528364849834
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7063403781979978
  10: 0.5975528364849835
  50: 0.31441601779755235
  100: 0.1955951056729697
  200: 0.11898220244716348
embed_seconds: 0.174873231
knn_seconds: 0.030175262
seconds: 0.230093966
git_commit: 615702fd6d0d6a972c6b022b61868d8958ea6eca
created: 2026-12-17T06:38:47Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
