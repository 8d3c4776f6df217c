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
teacher_checkpoint: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/teacher/ckpt_003000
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
tr_score: 0.6400904977375566
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7298642533936651
  10: 0.6400904977375556
  50: 0.532352941176469
  100: 0.4009457013574661
  200: 0.25994570135746664
embed_seconds: 0.905704325
knn_seconds: 0.240533762
seconds: 1.209321247
git_commit: 059a7f5bf44faf5c9b71a256cfe1eab5d6ed7765-dirty
created: 2026-12-17T05:37:14Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
