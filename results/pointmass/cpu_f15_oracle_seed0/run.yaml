run: cpu_f15_oracle_seed0
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: oracle
config: src/ssosil_learning/config/pointmass.yaml
overrides:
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
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pm15/pointmass/labels/144b72366a5c_f15_seed0.yaml
work_dir: /work/main/data/repro_pm15/pointmass/cpu_f15_oracle_seed0
commands: {}
runner_git_commit: 3453d2149960
updated: '2026-12-17T02:49:36Z'
dataset_key: 144b72366a5c
