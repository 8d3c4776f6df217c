round: 3
k: 50
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k50_seed2/pipeline/student_2/ckpt_008000
teacher_step: 8000
seed: 4
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 275400
num_covered: 5508
tr_score: 0.980079883805374
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9852941176470589
  10: 0.9817356572258515
  50: 0.9800798838053661
  100: 0.9797022512708601
  200: 0.9800308641975084
embed_seconds: 1.834067364
knn_seconds: 0.369201727
seconds: 2.261422283
git_commit: 781622cea86698df19e8fe88f1a30b668b3912ef
created: 2026-12-22T11:52:54Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
