env: pinpad
strategies:
- pairs
- pairs
budget: 52
seed: 2
dataset: /work/dm/pp/demos
truth: /work/al/truth_s2.yaml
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
  strategy: pairs
  embedding: last frames
  proposed: 26
  labelled: 26
  tasks: 16
  tasks_with_pair: 7
- round: 2
  strategy: pairs
  embedding: /work/al/runs/pairs_pairs_s2/round_1/pipeline/teacher
  proposed: 26
  labelled: 52
  tasks: 23
  tasks_with_pair: 14
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks:
  - 0
  - 2
  - 4
  - 7
  - 9
  - 10
  - 12
  - 14
  - 15
  - 19
  - 22
  - 28
phase: student_1
evaluation: eval_student_1
git_commit: 74ff559faa77
finished: '2026-12-24T21:55:43Z'
