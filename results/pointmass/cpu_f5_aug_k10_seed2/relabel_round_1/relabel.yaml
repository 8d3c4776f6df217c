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
teacher_checkpoint: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.05
num_demos: 6480
num_labelled: 324
num_unlabelled: 6156
pool_size: 6156
num_pairs: 61560
num_covered: 6156
tr_score: 0.9637426900584796
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9678362573099415
  10: 0.9637426900584769
  50: 0.9580604288498854
  100: 0.9543177387913919
  200: 0.9518258609486328
embed_seconds: 1.642317015
knn_seconds: 0.432691485
seconds: 2.112977726
git_commit: b322812c3b8c68ac919bc36b285479dcedde75b4
created: 2026-12-22T12:57:12Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
