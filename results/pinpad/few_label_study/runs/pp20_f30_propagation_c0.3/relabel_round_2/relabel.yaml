round: 2
k: 5
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: propagation
  min_confidence: 0.3
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/exp/pp20_f30_propagation_c0.3/student_1/ckpt_002000
teacher_step: 2000
seed: 1
dataset_dir: /work/main/data/main_job/pinpad/demos
dataset_fingerprint: db0bae3763a92155
labels_fingerprint: db0bae3763a92155
labelled_fraction: 0.3
num_demos: 522
num_labelled: 145
num_unlabelled: 377
pool_size: 377
num_pairs: 1839
num_covered: 373
tr_score: 0.6617727025557368
pseudo_task_accuracy: 0.7184986595174263
tr_scores:
  1: 0.6976127320954907
  10: 0.5923076923076922
  50: 0.18769230769230782
  100: 0.10575596816976116
  200: 0.05823607427055685
embed_seconds: 0.088254138
knn_seconds: 0.014686179
seconds: 0.114723772
git_commit: e26a7765e6280131d675b6fb031b91d4c1c8f1da-dirty
created: 2026-12-17T04:37:29Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
