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
teacher_checkpoint: /work/main/data/repro_pm5_1/pointmass/cpu_f5_aug_k10_seed1/pipeline/teacher/ckpt_008000
teacher_step: 8000
seed: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.05
num_demos: 6480
num_labelled: 324
num_unlabelled: 6156
pool_size: 6156
num_pairs: 61560
num_covered: 6156
tr_score: 0.955896686159844
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9616634178037686
  10: 0.9558966861598369
  50: 0.9467998700454568
  100: 0.9429694606887232
  200: 0.9391650422351834
embed_seconds: 1.660247813
knn_seconds: 0.406950578
seconds: 2.103440916
git_commit: 4fcd71daf04e3602b6cab62168b5f561a331ac00
created: 2026-12-22T12:21:25Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
