run: cpu_f100_contrastive_fold1_seed0
env: pinpad
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 0
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable: {}
iterative: false
fold: 1
held_out_tasks:
- 2
- 9
- 16
- 27
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/folds/pinpad/labels/149df7a479a4_f100_fold1_seed0.yaml
work_dir: /work/folds/pinpad/cpu_f100_contrastive_fold1_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/folds/pinpad/labels/149df7a479a4_f100_fold1_seed0.yaml
    --out /work/folds/pinpad/cpu_f100_contrastive_fold1_seed0/pipeline --rounds 0
    --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/folds/pinpad/cpu_f100_contrastive_fold1_seed0/pipeline/teacher
    dataset:=/work/main/data/pp100/demos labels:=/work/folds/pinpad/labels/149df7a479a4_f100_fold1_seed0.yaml
    trials:=100 seeds:=0 out:=/work/folds/pinpad/cpu_f100_contrastive_fold1_seed0/eval_teacher_100trials
    ns:=repro_14093_2
runner_git_commit: 366e8f18c108
updated: '2026-12-24T05:47:16Z'
dataset_key: 149df7a479a4
