run: cpu_f30_oracle_seed2
env: pinpad
scale: cpu
labelled_fraction: 0.3
variant: oracle
config: src/ssosil_learning/config/pinpad.yaml
overrides:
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
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_pp30_2/pinpad/labels/149df7a479a4_f30_seed2.yaml
work_dir: /work/main/data/repro_pp30_2/pinpad/cpu_f30_oracle_seed2
commands: {}
runner_git_commit: 419e3af99e80
updated: '2026-12-22T10:12:22Z'
dataset_key: 149df7a479a4
