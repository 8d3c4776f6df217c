env: pinpad
strategies:
- random
budget: 52
seed: 0
dataset: /work/dm/pp/demos
truth: /work/al/truth_s0.yaml
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
pipeline_args:
- --rounds
- '2'
- --selection
- self
- --label-clusters
- '52'
rounds:
- round: 1
  strategy: random
  embedding: last frames
  proposed: 52
  labelled: 52
  tasks: 23
  tasks_with_pair: 17
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks:
  - 1
  - 8
  - 16
  - 19
  - 20
  - 21
  - 23
  - 27
  - 29
phase: student_2
evaluation: /work/al/runs/random_lc52_s0/eval_student_2
git_commit: 159aedda9431
finished: '2026-12-25T01:57:29Z'
seconds: 812.0
