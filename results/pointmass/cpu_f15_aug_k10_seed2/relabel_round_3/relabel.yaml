round: 3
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
teacher_checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k10_seed2/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 4
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.9817175018155411
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9843863471314451
  10: 0.98171750181554
  50: 0.980094408133615
  100: 0.9797639796659187
  200: 0.9797857661582894
embed_seconds: 1.610394891
knn_seconds: 0.35797706
seconds: 2.002084235
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
created: 2026-12-22T11:04:48Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
