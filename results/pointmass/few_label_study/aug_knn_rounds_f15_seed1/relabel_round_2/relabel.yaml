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
teacher_checkpoint: /work/main/data/exp/pm15_aug_rounds_s1/student_1/ckpt_008000
teacher_step: 8000
seed: 2
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_fingerprint: 9ba608f1d94189dc
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.5735112563543936
pseudo_task_accuracy: -1
tr_scores:
  1: 0.5964052287581699
  10: 0.5735112563543936
  50: 0.5469389978213572
  100: 0.5318373275236004
  200: 0.514106753812637
embed_seconds: 4.338455127
knn_seconds: 0.612628088
seconds: 7.322908211
git_commit: d5dc6cc64d15d8085741fcd981f09fc6c0be38fd
created: 2026-12-17T11:59:24Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
