round: 3
k: 50
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 275400
num_covered: 5508
tr_score: 0.9727487291212782
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9747639796659404
  10: 0.9747276688453118
  50: 0.9727487291212604
  100: 0.9725816993463686
  200: 0.9726379811183334
embed_seconds: 1.644243273
knn_seconds: 0.358196376
seconds: 2.054817913
git_commit: 466177e3f84777968052d8b81779e987680273be
created: 2026-12-22T09:07:02Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
