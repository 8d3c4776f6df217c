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
teacher_checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_1/ckpt_008000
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
tr_score: 0.7852759622367466
pseudo_task_accuracy: -1
tr_scores:
  1: 0.8033769063180828
  10: 0.7852759622367561
  50: 0.7672657952069891
  100: 0.7594644153957834
  200: 0.7502187726942597
embed_seconds: 2.162226853
knn_seconds: 0.424574534
seconds: 2.638539364
git_commit: ccf6626a1c661c25a1384543d4f2257b63bfd774
created: 2026-12-18T03:54:38Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
