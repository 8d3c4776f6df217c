env: pointmass
strategies:
- clusters
- farthest
budget: 144
seed: 2
dataset: /work/dm/pm/demos
truth: /work/al/pm_truth_s2.yaml
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
pipeline_args:
- --rounds
- '1'
- --k
- '10'
- --student-set
- loss.self_supervised_weight=0.05
- --student-set
- loss.augment_labelled=false
- --warm-start
rounds:
- round: 1
  strategy: clusters
  embedding: last frames
  proposed: 72
  labelled: 72
  tasks: 8
  tasks_with_pair: 8
- round: 2
  strategy: farthest
  embedding: /work/al/runs/pm_clusters_farthest_s2/round_1/pipeline/teacher
  proposed: 72
  labelled: 144
  tasks: 9
  tasks_with_pair: 9
labels_used:
  labelled: 144
  validation: 0
  validation_read_by: none
  total: 144
  training_demos: 7200
  fraction: 0.02
  unpaired_tasks: []
phase: student_1
evaluation: /work/al/runs/pm_clusters_farthest_s2/eval_student_1
git_commit: 159aedda9431
finished: '2026-12-25T03:11:54Z'
seconds: 2903.3
