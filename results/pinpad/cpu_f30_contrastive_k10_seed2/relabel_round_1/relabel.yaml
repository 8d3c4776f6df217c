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
teacher_checkpoint: /work/main/data/repro_pp30_2/pinpad/cpu_f30_contrastive_k10_seed2/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 2
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_fingerprint: 32f48e5901dea707
labelled_fraction: 0.3
num_demos: 2340
num_labelled: 702
num_unlabelled: 1638
pool_size: 1638
num_pairs: 16380
num_covered: 1638
tr_score: 0.9795482295482295
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9786324786324786
  10: 0.9795482295482297
  50: 0.9778754578754594
  100: 0.6067277167277219
  200: 0.3072222222222241
embed_seconds: 0.181360652
knn_seconds: 0.04227967
seconds: 0.245042714
git_commit: 419e3af99e800ef472cdcfd7403515b47cc40c52
created: 2026-12-22T10:09:22Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
