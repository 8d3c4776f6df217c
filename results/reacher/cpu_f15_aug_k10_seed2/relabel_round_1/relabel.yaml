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
teacher_checkpoint: /work/rp3s2/reacher/cpu_f15_aug_k10_seed2/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 2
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
tr_score: 0.9933660130718954
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9941176470588236
  10: 0.9933660130718958
  50: 0.9902745098039223
  100: 0.9878790849673199
  200: 0.9846111111111028
embed_seconds: 0.927009438
knn_seconds: 0.154504123
seconds: 1.108325023
git_commit: 655ed0dadb233a97ec71472a52177efd6cdb86c4
created: 2026-12-24T17:14:37Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
