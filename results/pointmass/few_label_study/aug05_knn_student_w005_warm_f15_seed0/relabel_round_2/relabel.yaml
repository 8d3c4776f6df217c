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
teacher_checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_1/ckpt_008000
teacher_step: 8000
seed: 1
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
tr_score: 0.8748910675381264
pseudo_task_accuracy: -1
tr_scores:
  1: 0.885439360929557
  10: 0.8748910675381208
  50: 0.8689469862018834
  100: 0.8668336964415297
  200: 0.8648792665214212
embed_seconds: 2.192427439
knn_seconds: 0.409119692
seconds: 2.648612438
git_commit: ccf6626a1c661c25a1384543d4f2257b63bfd774
created: 2026-12-18T03:53:51Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
