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
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
labels_file: /work/reacherproto2/reacher/labels/79cb48ca87a4_f100_seed0.yaml
work_dir: /work/reacherproto2/reacher/cpu_f100_aug_seed0
commands: {}
runner_git_commit: 9ecd64e67de8
updated: '2026-12-24T14:45:04Z'
dataset_key: 79cb48ca87a4
