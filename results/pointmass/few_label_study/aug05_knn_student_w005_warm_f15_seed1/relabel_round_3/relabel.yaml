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
teacher_checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_2/ckpt_008000
teacher_step: 8000
seed: 3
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
tr_score: 0.8270152505446623
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8420479302832244
  10: 0.8270152505446647
  50: 0.8141830065359528
  100: 0.8081644880174165
  200: 0.8007116920842374
embed_seconds: 6.699906932
knn_seconds: 1.32189064
seconds: 8.187012112
git_commit: 763193260893d6584b45f5055aee1be801fbb50e
created: 2026-12-18T05:22:27Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
