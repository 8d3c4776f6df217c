round: 4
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
teacher_checkpoint: /work/main/data/exp/pp5_rounds_s0/student_3/ckpt_003000
teacher_step: 3000
seed: 3
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 22100
num_covered: 2210
tr_score: 0.8985972850678733
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9217194570135746
  10: 0.898597285067873
  50: 0.8628054298642565
  100: 0.6723981900452485
  200: 0.3736402714932074
embed_seconds: 2.014623125
knn_seconds: 0.406996843
seconds: 2.526585031
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f
created: 2026-12-17T08:17:54Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
