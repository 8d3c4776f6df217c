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
teacher_checkpoint: /work/main/data/repro_pp10_s1/pinpad/cpu_f10_self_k10_seed1/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
labelled_fraction: 0.1
num_demos: 2340
num_labelled: 234
num_unlabelled: 2106
pool_size: 2106
num_pairs: 2106
num_covered: 2106
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9249762583095916
  10: 0.9130579297245994
  50: 0.9009306742640136
  100: 0.6899810066476763
  200: 0.36248812915479356
embed_seconds: 0.601816395
knn_seconds: 0.118634105
seconds: 1.025535926
git_commit: c28b9e5ebf0328ae5026a569b9ca61a137468c61
created: 2026-12-17T09:17:46Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
