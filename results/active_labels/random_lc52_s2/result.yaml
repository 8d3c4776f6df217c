env: pinpad
strategies:
- random
budget: 52
seed: 2
dataset: /work/dm/pp/demos
truth: /work/al/truth_s2.yaml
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
  tasks: 25
  tasks_with_pair: 14
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks:
  - 1
  - 6
  - 7
  - 12
  - 14
  - 17
  - 20
  - 21
  - 22
  - 23
  - 25
  - 28
phase: student_2
evaluation: /work/al/runs/random_lc52_s2/eval_student_2
git_commit: 159aedda9431
finished: '2026-12-25T02:19:33Z'
seconds: 609.0
