run: cpu_f15_oracle_seed2
env: reacher
scale: cpu
labelled_fraction: 0.15
variant: oracle
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
- loss.contrastive_weight=0
- model.conditioning=task
seed: 2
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
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
labels_file: /work/rp3s2/reacher/labels/d58853919bcb_f15_seed2.yaml
work_dir: /work/rp3s2/reacher/cpu_f15_oracle_seed2
commands: {}
runner_git_commit: 5513b3b77055
updated: '2026-12-24T17:26:32Z'
dataset_key: d58853919bcb
