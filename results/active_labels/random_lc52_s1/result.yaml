env: pinpad
strategies:
- random
budget: 52
seed: 1
dataset: /work/dm/pp/demos
truth: /work/al/truth_s1.yaml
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
  - 2
  - 12
  - 13
  - 16
  - 19
  - 21
  - 26
  - 27
  - 28
phase: student_2
evaluation: /work/al/runs/random_lc52_s1/eval_student_2
git_commit: 159aedda9431
finished: '2026-12-25T02:09:24Z'
seconds: 713.9
