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
teacher_checkpoint: /work/main/data/exp/pp100_f5_knn_c0/student_1/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
labelled_fraction: 0.05
num_demos: 2610
num_labelled: 145
num_unlabelled: 2465
pool_size: 2465
num_pairs: 24650
num_covered: 2465
tr_score: 0.8308722109533468
pseudo_task_accuracy: -1
tr_scores:
  1: 0.867342799188641
  10: 0.8308722109533475
  50: 0.7799513184584251
  100: 0.586312373225158
  200: 0.3396612576064867
embed_seconds: 0.484656365
knn_seconds: 0.129019398
seconds: 0.6393634
git_commit: eb0b7bd80cc61cab6d77e542f81af5491d20765b-dirty
created: 2026-12-17T04:50:32Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
