round: 2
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
teacher_checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k10_seed2/pipeline/student_1/ckpt_008000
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
num_pairs: 55080
num_covered: 5508
tr_score: 0.9805374001452433
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9818445896877269
  10: 0.9805374001452414
  50: 0.978943355119816
  100: 0.97853485838778
  200: 0.9787318445896588
embed_seconds: 1.960106237
knn_seconds: 0.346544248
seconds: 4.877741873
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
created: 2026-12-22T10:53:26Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
