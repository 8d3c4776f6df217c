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
teacher_checkpoint: /work/main/data/repro_pm5_0/pointmass/cpu_f5_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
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
tr_score: 0.9575860948667966
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9626380766731644
  10: 0.9575860948667896
  50: 0.9491682910980873
  100: 0.9448391812865167
  200: 0.9419379467186199
embed_seconds: 1.726703226
knn_seconds: 0.417881988
seconds: 2.18196689
git_commit: 08e5bb79cf0108fe72b2b43f5d1d1089e61339fc
created: 2026-12-22T11:58:48Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
