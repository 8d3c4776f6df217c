round: 2
k: 200
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 1101600
num_covered: 5508
tr_score: 0.9706908133623819
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9769426289034132
  10: 0.9736564996368896
  50: 0.9712781408859651
  100: 0.9705737109658249
  200: 0.9706908133623363
embed_seconds: 1.819290369
knn_seconds: 0.349623209
seconds: 2.287941646
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
created: 2026-12-22T11:20:54Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
