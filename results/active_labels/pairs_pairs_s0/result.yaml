env: pinpad
strategies:
- pairs
- pairs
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
  strategy: pairs
  embedding: last frames
  proposed: 26
  labelled: 26
  tasks: 17
  tasks_with_pair: 5
- round: 2
  strategy: pairs
  embedding: /work/al/runs/pairs_pairs_s0/round_1/pipeline/teacher
  proposed: 26
  labelled: 52
  tasks: 25
  tasks_with_pair: 15
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks:
  - 0
  - 6
  - 7
  - 8
  - 9
  - 10
  - 12
  - 17
  - 19
  - 20
  - 22
phase: student_1
evaluation: eval_student_1
git_commit: f485d35a4404-dirty
finished: '2026-12-24T21:39:00Z'
