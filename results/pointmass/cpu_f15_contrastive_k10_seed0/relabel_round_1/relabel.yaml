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
teacher_checkpoint: /work/main/data/repro_pmB/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 0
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
tr_score: 0.25168845315904137
pseudo_task_accuracy: -1
tr_scores:
  1: 0.2643427741466957
  10: 0.25168845315903954
  50: 0.24472040668118955
  100: 0.24095679012345622
  200: 0.2336120188816242
embed_seconds: 1.870159556
knn_seconds: 0.453943354
seconds: 2.367078174
git_commit: 059a7f5bf44faf5c9b71a256cfe1eab5d6ed7765-dirty
created: 2026-12-17T05:32:38Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
