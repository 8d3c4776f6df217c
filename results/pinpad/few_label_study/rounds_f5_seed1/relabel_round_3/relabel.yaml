round: 3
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
teacher_checkpoint: /work/main/data/exp/pp5_rounds_s1/student_2/ckpt_003000
teacher_step: 3000
seed: 3
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: d60c6936aadc0163
labels_fingerprint: d60c6936aadc0163
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 22100
num_covered: 2210
tr_score: 0.8453846153846154
pseudo_task_accuracy: -1
tr_scores:
  1: 0.895475113122172
  10: 0.8453846153846167
  50: 0.7861809954751169
  100: 0.609113122171944
  200: 0.36005429864252664
embed_seconds: 0.884133912
knn_seconds: 0.168653961
seconds: 1.101195304
git_commit: 8811966d235349c7cd643797a41bf900cabe6315-dirty
created: 2026-12-17T14:11:21Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
