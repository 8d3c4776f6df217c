round: 1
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
teacher_checkpoint: /work/al/runs/pm_clusters_farthest_s2/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/dm/pm/demos
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.02
num_demos: 6480
num_labelled: 144
num_unlabelled: 6336
pool_size: 6336
num_pairs: 63360
num_covered: 6336
tr_score: 0.9307449494949495
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9452335858585859
  10: 0.93074494949494
  50: 0.9132291666666434
  100: 0.9051909722222037
  200: 0.8954790088383698
embed_seconds: 2.433830422
knn_seconds: 0.642682985
seconds: 3.114392504
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:55:48Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
