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
teacher_checkpoint: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_fingerprint: cba148744d09dfee
labelled_fraction: 0.1
num_demos: 2340
num_labelled: 234
num_unlabelled: 2106
pool_size: 2106
num_pairs: 21060
num_covered: 2106
tr_score: 0.9040360873694206
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9131054131054132
  10: 0.9040360873694236
  50: 0.8714814814814904
  100: 0.6518660968661023
  200: 0.35126780626780507
embed_seconds: 0.497408807
knn_seconds: 0.1114855
seconds: 0.634716006
git_commit: c28b9e5ebf0328ae5026a569b9ca61a137468c61
created: 2026-12-17T09:10:35Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
