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
teacher_checkpoint: /work/main/data/exp/pm30_augself_s0/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_fingerprint: a9ad4a38e0fb0313
labelled_fraction: 0.3
num_demos: 6480
num_labelled: 1944
num_unlabelled: 4536
pool_size: 4536
num_pairs: 4536
num_covered: 4536
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8917548500881834
  10: 0.8867945326278792
  50: 0.8809259259259445
  100: 0.8796318342151525
  200: 0.8781635802469105
embed_seconds: 6.212144688
knn_seconds: 0.771941893
seconds: 7.116481975
git_commit: 8811966d235349c7cd643797a41bf900cabe6315-dirty
created: 2026-12-17T14:24:36Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
