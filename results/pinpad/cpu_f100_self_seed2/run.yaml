run: cpu_f100_self_seed2
env: pinpad
scale: cpu
labelled_fraction: 1.0
variant: self
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 2
k: 10
steps: null
rounds: 0
methods: {}
not_applicable:
  +Contrastive+Self-pairs: no unlabelled demos at 100 %
iterative: false
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_ppB/pinpad/labels/5d18f2c4387c_f100_seed2.yaml
work_dir: /work/main/data/repro_ppB/pinpad/cpu_f100_self_seed2
commands: {}
runner_git_commit: a8599999f1b1-dirty
updated: '2026-12-17T05:25:25Z'
dataset_key: 5d18f2c4387c
