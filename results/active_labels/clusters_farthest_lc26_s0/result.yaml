env: pinpad
strategies:
- clusters
- farthest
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
- '26'
rounds:
- round: 1
  strategy: clusters
  embedding: last frames
  proposed: 26
  labelled: 26
  tasks: 18
  tasks_with_pair: 5
- round: 2
  strategy: farthest
  embedding: /work/al/runs/clusters_farthest_lc26_s0/round_1/pipeline/teacher
  proposed: 26
  labelled: 52
  tasks: 23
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
  - 1
  - 6
  - 7
  - 13
  - 14
  - 19
  - 21
  - 23
  - 27
  - 29
phase: student_2
evaluation: /work/al/runs/clusters_farthest_lc26_s0/eval_student_2
git_commit: 159aedda9431
finished: '2026-12-25T02:43:04Z'
seconds: 295.5
