env: pointmass
strategies:
- random
budget: 144
seed: 1
dataset: /work/dm/pm/demos
truth: /work/al/pm_truth_s1.yaml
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
  strategy: random
  embedding: last frames
  proposed: 144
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
evaluation: eval_student_1
git_commit: 88c6e12aaf45
finished: '2026-12-24T22:46:58Z'
