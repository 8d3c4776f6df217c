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
teacher_checkpoint: /work/rp3/reacher/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
dataset_fingerprint: 96b9d69f46cd10d5
labels_fingerprint: 96b9d69f46cd10d5
labelled_fraction: 0.15
num_demos: 3600
num_labelled: 540
num_unlabelled: 3060
pool_size: 3060
num_pairs: 30600
num_covered: 3060
tr_score: 0.9899673202614379
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9915032679738562
  10: 0.9899673202614385
  50: 0.9867712418300666
  100: 0.9842843137254854
  200: 0.9798627450980156
embed_seconds: 1.940603578
knn_seconds: 0.252752899
seconds: 2.234026123
git_commit: 5513b3b77055621a3da5e5331a83ad1d418151f1
created: 2026-12-24T16:48:17Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
