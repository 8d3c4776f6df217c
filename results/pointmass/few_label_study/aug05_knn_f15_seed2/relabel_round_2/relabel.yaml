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
teacher_checkpoint: /work/main/data/exp/pm15_aug05knn_s2/student_1/ckpt_008000
teacher_step: 8000
seed: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_fingerprint: a9ad4a38e0fb0313
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.710239651416122
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7492737835875091
  10: 0.7102396514161319
  50: 0.6782098765432213
  100: 0.6611728395061707
  200: 0.6405982207697865
embed_seconds: 1.934588615
knn_seconds: 0.425994532
seconds: 2.406454038
git_commit: 04941b5b932f0bd93032c6582d918542d0fd658d
created: 2026-12-18T01:02:45Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
