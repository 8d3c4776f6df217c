run: cpu_f100_aug_seed0
env: reacher
scale: cpu
labelled_fraction: 1.0
variant: aug
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
seed: 0
k: 10
steps: null
rounds: 0
methods: {}
not_applicable:
  +Contrastive+Aug+Relabel (tuned): no unlabelled demos at 100 %
iterative: false
fold: null
held_out_tasks:
- 6
- 11
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
labels_file: /work/rp3/reacher/labels/d58853919bcb_f100_seed0.yaml
work_dir: /work/rp3/reacher/cpu_f100_aug_seed0
commands: {}
runner_git_commit: 5513b3b77055
updated: '2026-12-24T16:18:09Z'
dataset_key: d58853919bcb
