round: 1
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/teacher/ckpt_003000
teacher_step: 3000
seed: 0
dataset_dir: /work/main/data/repro/pinpad/demos_100pt_seed0
dataset_fingerprint: d7a6bef7f2cd072e
labels_fingerprint: d7a6bef7f2cd072e
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 22100
tr_score: 0.2645701357466063
tr_scores:
  1: 0.34705882352941175
  10: 0.26457013574660876
  50: 0.19447058823529495
  100: 0.16194570135746617
  200: 0.12955656108597258
embed_seconds: 1.375601101
knn_seconds: 0.169191492
seconds: 1.590171737
git_commit: 34306f7c3ae19808f5e3e9336baf93f730e963a6
created: 2026-12-13T21:57:29Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
