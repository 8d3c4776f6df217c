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
teacher_checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s2/teacher/ckpt_008000
teacher_step: 8000
seed: 2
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
tr_score: 0.9694807552650689
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9720406681190995
  10: 0.969480755265069
  50: 0.967098765432093
  100: 0.966483297022481
  200: 0.9666149237472405
embed_seconds: 1.936066873
knn_seconds: 0.436336338
seconds: 4.264970385
git_commit: 9e196c731fccc6c7e7879919813060c98c4cb47b
created: 2026-12-18T08:58:19Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
