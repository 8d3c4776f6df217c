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
teacher_checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k100_seed0/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 1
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
tr_score: 0.987826797385621
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9911038489469862
  10: 0.9883805374001444
  50: 0.9879811183732718
  100: 0.9878267973856133
  200: 0.987575344952789
embed_seconds: 1.345204109
knn_seconds: 0.347599247
seconds: 1.763899198
git_commit: e12b5b1f474a3b494f24684110b49f1ad512c999
created: 2026-12-22T09:28:10Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
