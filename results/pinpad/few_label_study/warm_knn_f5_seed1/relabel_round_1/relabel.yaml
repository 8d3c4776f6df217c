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
teacher_checkpoint: /work/main/data/exp/pp5_warm_s1/teacher/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: d60c6936aadc0163
labels_fingerprint: d60c6936aadc0163
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 22100
num_covered: 2210
tr_score: 0.6400904977375566
pseudo_task_accuracy: -1
tr_scores:
  1: 0.7298642533936651
  10: 0.6400904977375556
  50: 0.532352941176469
  100: 0.4009457013574661
  200: 0.25994570135746664
embed_seconds: 0.829660822
knn_seconds: 0.146327832
seconds: 1.37776268
git_commit: 9c5710f02a5f25d51bbe0dfba85877c916e94918
created: 2026-12-18T03:30:10Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
