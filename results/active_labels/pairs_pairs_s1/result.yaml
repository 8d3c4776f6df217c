env: pinpad
strategies:
- pairs
- pairs
budget: 52
seed: 1
dataset: /work/dm/pp/demos
truth: /work/al/truth_s1.yaml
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
  tasks: 14
  tasks_with_pair: 6
- round: 2
  strategy: pairs
  embedding: /work/al/runs/pairs_pairs_s1/round_1/pipeline/teacher
  proposed: 26
  labelled: 52
  tasks: 21
  tasks_with_pair: 13
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks:
  - 1
  - 2
  - 7
  - 9
  - 12
  - 14
  - 15
  - 16
  - 17
  - 19
  - 20
  - 25
  - 28
phase: student_1
evaluation: eval_student_1
git_commit: f485d35a4404-dirty
finished: '2026-12-24T21:45:46Z'
