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
teacher_checkpoint: /work/main/data/repro_ppY/pinpad/cpu_f10_self_k10_seed0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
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
  1: 0.9040835707502374
  10: 0.8961538461538489
  50: 0.8756030389363807
  100: 0.6664767331434069
  200: 0.3563888888888879
embed_seconds: 0.421978235
knn_seconds: 0.094619134
seconds: 0.539519681
git_commit: 8765248a4d677c6fb368e46e8ce723a5d6fdd4d6
created: 2026-12-17T06:20:27Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
