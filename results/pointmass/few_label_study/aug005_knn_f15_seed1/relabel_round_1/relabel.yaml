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
teacher_checkpoint: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 1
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
tr_score: 0.5134531590413943
pseudo_task_accuracy: -1
tr_scores:
  1: 0.5513798111837328
  10: 0.5134531590413931
  50: 0.4885657225853387
  100: 0.4754375453885294
  200: 0.4597975671750189
embed_seconds: 4.300298889
knn_seconds: 0.681341686
seconds: 5.0690081
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f-dirty
created: 2026-12-17T08:34:42Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
