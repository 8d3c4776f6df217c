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
- '1'
- --k
- '10'
- --selection
- self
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
phase: student_1
evaluation: eval_student_1
git_commit: c809bda4fee5-dirty
finished: '2026-12-24T21:26:37Z'
