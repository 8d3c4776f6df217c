round: 2
k: 10
request:
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  threads: 1
  report_ks: [1, 10, 50, 100, 200]
teacher_checkpoint: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_1/ckpt_003000
teacher_step: 3000
seed: 1
dataset_dir: /work/main/data/repro/pinpad/demos_100pt_seed0
dataset_fingerprint: d7a6bef7f2cd072e
labels_fingerprint: d7a6bef7f2cd072e
labelled_fraction: 0.05
num_demos: 2340
num_labelled: 130
num_unlabelled: 2210
pool_size: 2210
num_pairs: 22100
tr_score: 0.4515837104072398
tr_scores:
  1: 0.5484162895927602
  10: 0.45158371040724027
  50: 0.34804524886877736
  100: 0.28633484162895945
  200: 0.22286651583710407
embed_seconds: 4.289723354
knn_seconds: 0.190867249
seconds: 4.964310532
git_commit: dbf4e8d92bbd17a145cd0a090a5d582371963d14
created: 2026-12-13T22:09:31Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
