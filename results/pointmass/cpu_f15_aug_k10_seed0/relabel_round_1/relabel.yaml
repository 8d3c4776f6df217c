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
teacher_checkpoint: /work/main/data/repro_pmW0/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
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
tr_score: 0.8378721859114016
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8543936092955701
  10: 0.8378721859114012
  50: 0.828177196804653
  100: 0.8235185185185093
  200: 0.8190777051561254
embed_seconds: 2.100147891
knn_seconds: 0.428023242
seconds: 4.561079967
git_commit: 202b3684ebf1025c8f3d571b67305c8fa5615df5
created: 2026-12-18T04:07:44Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
