round: 1
k: 5
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/exp/pp20_f30_knn_c0/teacher/ckpt_002000
teacher_step: 2000
seed: 0
dataset_dir: /work/main/data/main_job/pinpad/demos
dataset_fingerprint: db0bae3763a92155
labels_fingerprint: db0bae3763a92155
labelled_fraction: 0.3
num_demos: 522
num_labelled: 145
num_unlabelled: 377
pool_size: 377
num_pairs: 1885
num_covered: 377
tr_score: 0.46312997347480106
pseudo_task_accuracy: -1
tr_scores:
  1: 0.5278514588859416
  10: 0.39336870026525134
  50: 0.1575066312997347
  100: 0.09732095490716168
  200: 0.05555702917771867
embed_seconds: 0.225423629
knn_seconds: 0.024925308
seconds: 0.44237959
git_commit: unknown
created: 2026-12-17T05:35:59Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
