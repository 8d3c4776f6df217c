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
teacher_checkpoint: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
dataset_fingerprint: 91de05c854d0a643
labels_fingerprint: 91de05c854d0a643
labelled_fraction: 0.15
num_demos: 3600
num_labelled: 540
num_unlabelled: 3060
pool_size: 3060
num_pairs: 30600
num_covered: 3060
tr_score: 0.9932679738562091
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9928104575163399
  10: 0.9932679738562099
  50: 0.9917320261437916
  100: 0.990885620915029
  200: 0.9891535947712312
embed_seconds: 0.666738237
knn_seconds: 0.13451814
seconds: 0.825313498
git_commit: dab7175e398768eb1c2f30797b40e41e171c0872
created: 2026-12-24T15:03:41Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
