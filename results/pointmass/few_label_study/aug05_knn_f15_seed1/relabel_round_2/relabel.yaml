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
teacher_checkpoint: /work/main/data/exp/pm15_aug05knn_s1/student_1/ckpt_008000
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
tr_score: 0.8089324618736383
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8269789397240378
  10: 0.808932461873649
  50: 0.7900508351488961
  100: 0.7812436456063875
  200: 0.7700544662309355
embed_seconds: 2.058045828
knn_seconds: 0.427361432
seconds: 2.531076554
git_commit: 04941b5b932f0bd93032c6582d918542d0fd658d
created: 2026-12-18T01:02:44Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
