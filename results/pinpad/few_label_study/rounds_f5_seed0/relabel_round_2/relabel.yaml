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
teacher_checkpoint: /work/main/data/exp/pp5_rounds_s0/student_1/ckpt_003000
teacher_step: 3000
seed: 1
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
tr_score: 0.7692760180995475
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8135746606334842
  10: 0.7692760180995508
  50: 0.6819095022624446
  100: 0.5156832579185507
  200: 0.3210090497737564
embed_seconds: 1.894722024
knn_seconds: 0.418719795
seconds: 3.360052993
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f
created: 2026-12-17T07:31:59Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
