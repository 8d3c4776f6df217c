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
teacher_checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k10_seed1/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 2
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
tr_score: 0.9731844589687727
pseudo_task_accuracy: -1
tr_scores:
  1: 0.976397966594045
  10: 0.973184458968769
  50: 0.971129266521405
  100: 0.9705501089324154
  200: 0.9708169934640047
embed_seconds: 1.911782251
knn_seconds: 0.353838552
seconds: 4.831647649
git_commit: c5d1e9b1d42a83fd29b4608f66aa1ae6ff234950
created: 2026-12-22T08:16:37Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
