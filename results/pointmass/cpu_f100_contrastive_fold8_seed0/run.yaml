run: cpu_f100_contrastive_fold8_seed0
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 0
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable: {}
iterative: false
fold: 8
held_out_tasks:
- 8
dataset_dir: /work/main/data/repro/pointmass/demos_800pt_seed0
labels_file: /work/folds10/pointmass/labels/58eb93128d47_f100_fold8_seed0.yaml
work_dir: /work/folds10/pointmass/cpu_f100_contrastive_fold8_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/repro/pointmass/demos_800pt_seed0 --labels /work/folds10/pointmass/labels/58eb93128d47_f100_fold8_seed0.yaml
    --out /work/folds10/pointmass/cpu_f100_contrastive_fold8_seed0/pipeline --rounds
    0 --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/folds10/pointmass/cpu_f100_contrastive_fold8_seed0/pipeline/teacher
    dataset:=/work/main/data/repro/pointmass/demos_800pt_seed0 labels:=/work/folds10/pointmass/labels/58eb93128d47_f100_fold8_seed0.yaml
    trials:=100 seeds:=0 out:=/work/folds10/pointmass/cpu_f100_contrastive_fold8_seed0/eval_teacher_100trials
    ns:=repro_910_9
runner_git_commit: a3118ea81c40-dirty
updated: '2026-12-24T06:02:59Z'
dataset_key: 58eb93128d47
