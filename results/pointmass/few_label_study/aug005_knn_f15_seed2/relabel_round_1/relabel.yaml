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
teacher_checkpoint: /work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/pipeline/teacher/ckpt_008000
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
tr_score: 0.44389978213507625
pseudo_task_accuracy: -1
tr_scores:
  1: 0.49092229484386346
  10: 0.44389978213507475
  50: 0.40727305737109487
  100: 0.38818990559186517
  200: 0.3678558460421192
embed_seconds: 3.656050488
knn_seconds: 0.657284405
seconds: 4.366507859
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f-dirty
created: 2026-12-17T08:34:45Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
