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
teacher_checkpoint: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_fingerprint: 9ba608f1d94189dc
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.5477487291212781
pseudo_task_accuracy: -1
tr_scores:
  1: 0.5777051561365287
  10: 0.5477487291212797
  50: 0.5242846768336976
  100: 0.510332244008716
  200: 0.4939696804647779
embed_seconds: 2.589756315
knn_seconds: 0.511645453
seconds: 3.151704753
git_commit: 4b4de2580053f5be603c72bc1dc828ce6fd4daa8-dirty
created: 2026-12-17T07:19:33Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
