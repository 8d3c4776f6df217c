run: cpu_f15_oracle_seed0
env: reacher
scale: cpu
labelled_fraction: 0.15
variant: oracle
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
- loss.contrastive_weight=0
- model.conditioning=task
seed: 0
k: 10
steps: null
rounds: 0
methods: {}
not_applicable:
  Oracle: the oracle is trained fully labelled (see 100 %)
iterative: false
fold: null
held_out_tasks:
- 6
- 11
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
labels_file: /work/reacherproto2/reacher/labels/79cb48ca87a4_f15_seed0.yaml
work_dir: /work/reacherproto2/reacher/cpu_f15_oracle_seed0
commands: {}
runner_git_commit: 9ecd64e67de8
updated: '2026-12-24T15:16:07Z'
dataset_key: 79cb48ca87a4
