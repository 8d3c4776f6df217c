round: 2
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 52
  seed: 3
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/al/runs/random_lc52_s1/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.02
num_demos: 2340
num_labelled: 52
num_unlabelled: 2288
pool_size: 1148
num_pairs: 1148
num_covered: 1148
num_pseudo_labelled: 1140
pseudo_labels: pseudo_labels.yaml
pseudo_label_accuracy: 0.8482456140350877
tr_score: 1
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9790940766550522
  10: 0.9624564459930308
  50: 0.8693031358885035
  100: 0.6402787456446032
  200: 0.329660278745646
embed_seconds: 0.588184631
knn_seconds: 0.028483109
seconds: 0.690232855
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
created: 2026-12-25T02:04:37Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml, pseudo_labels.yaml]
