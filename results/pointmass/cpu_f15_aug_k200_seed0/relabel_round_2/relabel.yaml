round: 2
k: 200
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 1101600
num_covered: 5508
tr_score: 0.9875308641975309
pseudo_task_accuracy: -1
tr_scores:
  1: 0.990559186637618
  10: 0.9890341321713864
  50: 0.9882607116920809
  100: 0.9878467683369582
  200: 0.9875308641975259
embed_seconds: 1.341664738
knn_seconds: 0.345334939
seconds: 1.806270502
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
created: 2026-12-22T10:42:17Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
