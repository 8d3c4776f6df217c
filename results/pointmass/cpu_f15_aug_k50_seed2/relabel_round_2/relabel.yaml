round: 2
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
teacher_checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k50_seed2/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 3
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
tr_score: 0.9787726942628904
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9829339143064634
  10: 0.9795751633986906
  50: 0.9787726942628803
  100: 0.978338779956407
  200: 0.9785094408133378
embed_seconds: 1.683434554
knn_seconds: 0.363801039
seconds: 2.101842168
git_commit: 781622cea86698df19e8fe88f1a30b668b3912ef
created: 2026-12-22T11:41:08Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
