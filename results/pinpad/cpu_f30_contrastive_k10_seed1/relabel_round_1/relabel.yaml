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
teacher_checkpoint: /work/main/data/repro_pp30_1/pinpad/cpu_f30_contrastive_k10_seed1/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.3
num_demos: 2340
num_labelled: 702
num_unlabelled: 1638
pool_size: 1638
num_pairs: 16380
num_covered: 1638
tr_score: 0.9804639804639804
pseudo_task_accuracy: -1
tr_scores:
  1: 0.981074481074481
  10: 0.9804639804639806
  50: 0.9798901098901106
  100: 0.60284493284494
  200: 0.3033547008547046
embed_seconds: 0.182117746
knn_seconds: 0.050551625
seconds: 0.251318109
git_commit: 6fae5c258119ac8e47e5d174d8ba6f274bd2bbf4
created: 2026-12-22T10:03:14Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
