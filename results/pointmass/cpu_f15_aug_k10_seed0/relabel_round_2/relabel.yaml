round: 2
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
teacher_checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1/ckpt_008000
teacher_step: 8000
seed: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_fingerprint: 368751acdbe76340
labelled_fraction: 0.15
num_demos: 6480
num_labelled: 972
num_unlabelled: 5508
pool_size: 5508
num_pairs: 55080
num_covered: 5508
tr_score: 0.9890522875816994
pseudo_task_accuracy: -1
tr_scores:
  1: 0.9903776325344953
  10: 0.9890522875816985
  50: 0.988235294117645
  100: 0.9878376906318037
  200: 0.9873665577341998
embed_seconds: 1.795496828
knn_seconds: 0.344234274
seconds: 4.722124915
git_commit: 11aa1f6de69e207aef3afadb74c5f89381339ae7
created: 2026-12-22T08:10:27Z
files: [embeddings.csv, pseudo_pairs.csv, relabel.yaml]
