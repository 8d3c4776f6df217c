env: pinpad
strategies:
- 'stratified (2 of every task: no labeller can choose so)'
budget: 52
seed: 0
rounds:
- tasks_with_pair: 26
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: []
evaluation: eval_student_1
pipeline_args:
- --rounds
- '1'
- --k
- '10'
- --selection
- self
