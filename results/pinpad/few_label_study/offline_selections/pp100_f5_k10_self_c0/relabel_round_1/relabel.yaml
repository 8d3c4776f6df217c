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
teacher_checkpoint: /work/main/data/exp/pp100_f5_teacher/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
labelled_fraction: 0.05
num_demos: 2610
num_labelled: 145
num_unlabelled: 2465
pool_size: 2465
num_pairs: 2465
num_covered: 2465
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7448275862068966
  10: 0.6821906693711985
  50: 0.5436186612576039
  100: 0.39382555780933004
  200: 0.25026572008113546
embed_seconds: 0.973297701
knn_seconds: 0.289613864
seconds: 1.80634677
git_commit: unknown
created: 2026-12-17T05:36:39Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
