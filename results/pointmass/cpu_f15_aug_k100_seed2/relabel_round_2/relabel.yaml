round: 2
k: 100
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_1/ckpt_008000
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
num_pairs: 550800
num_covered: 5508
tr_score: 0.9787599854756718
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9820261437908496
  10: 0.9806281771968025
  50: 0.9793246187363736
  100: 0.9787599854756536
  200: 0.9789760348583658
embed_seconds: 1.697487247
knn_seconds: 0.351782518
seconds: 2.131032881
git_commit: ea2f97a8a5e9a9c266b91448662e6c08bc7f35ad
created: 2026-12-22T12:20:41Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
