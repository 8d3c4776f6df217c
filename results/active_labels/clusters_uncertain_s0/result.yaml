env: pinpad
strategies:
- clusters
- uncertain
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
  strategy: clusters
  embedding: last frames
  proposed: 26
  labelled: 26
  tasks: 18
  tasks_with_pair: 5
- round: 2
  strategy: uncertain
  embedding: /work/al/runs/clusters_uncertain_s0/round_1/pipeline/teacher
  proposed: 26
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
  - 6
  - 9
  - 14
  - 17
  - 19
  - 23
  - 26
  - 27
phase: student_1
evaluation: eval_student_1
git_commit: c809bda4fee5-dirty
finished: '2026-12-24T21:21:28Z'
