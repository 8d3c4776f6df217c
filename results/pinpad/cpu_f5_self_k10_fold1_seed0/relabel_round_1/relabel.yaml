round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 2210
num_covered: 2210
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7619909502262443
  10: 0.681221719457016
  50: 0.53699547511312
  100: 0.37949773755656147
  200: 0.24363574660633477
embed_seconds: 0.233192028
knn_seconds: 0.098860873
seconds: 0.355278273
git_commit: a90eea6e1e18a9db5631bd4eca5b91a52aa01481
created: 2026-12-24T05:58:54Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
