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
teacher_checkpoint: /work/main/data/exp/pm15_augself_s0/teacher/ckpt_008000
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
num_pairs: 5508
num_covered: 5508
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.5777051561365287
  10: 0.5477487291212797
  50: 0.5242846768336976
  100: 0.510332244008716
  200: 0.4939696804647779
embed_seconds: 12.513429144
knn_seconds: 2.514615226
seconds: 28.816278933
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f-dirty
created: 2026-12-17T07:59:00Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
