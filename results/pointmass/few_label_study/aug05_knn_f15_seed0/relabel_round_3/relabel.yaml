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
teacher_checkpoint: /work/main/data/exp/pm15_aug05knn_s0/student_2/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_fingerprint: a9ad4a38e0fb0313
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.8826252723311547
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8937908496732027
  10: 0.8826252723311585
  50: 0.8748184458968761
  100: 0.8716430646332405
  200: 0.8681608569353492
embed_seconds: 2.175218202
knn_seconds: 0.460646214
seconds: 2.683005875
git_commit: 511d5676eab95de01c3db6ffb0b8ceda27cb51dd-dirty
created: 2026-12-17T23:45:22Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
