round: 2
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
teacher_checkpoint: /work/main/data/exp/pp5_rounds_s2/student_1/ckpt_003000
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
tr_score: 0.7613574660633484
pseudo_task_accuracy: -1
tr_scores:
  1: 0.818552036199095
  10: 0.7613574660633519
  50: 0.6649230769230807
  100: 0.5047918552036187
  200: 0.31700452488687636
embed_seconds: 0.777097599
knn_seconds: 0.149788884
seconds: 0.970172332
git_commit: 5df9370956d5687e61cbe37472c4cb18711137db-dirty
created: 2026-12-17T14:55:52Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
