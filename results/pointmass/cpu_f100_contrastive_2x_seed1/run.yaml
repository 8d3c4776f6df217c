run: cpu_f100_contrastive_2x_seed1
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive_2x
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 1
k: 10
steps: 16000
rounds: 0
methods:
  +Contrastive (2x steps): teacher
not_applicable: {}
iterative: false
fold: null
held_out_tasks:
- 9
dataset_dir: /work/main/data/repro/pointmass/demos_800pt_seed0
labels_file: /work/main/data/repro/pointmass/labels/58eb93128d47_f100_seed1.yaml
work_dir: /work/main/data/repro/pointmass/cpu_f100_contrastive_2x_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/repro/pointmass/demos_800pt_seed0 --labels /work/main/data/repro/pointmass/labels/58eb93128d47_f100_seed1.yaml
    --out /work/main/data/repro/pointmass/cpu_f100_contrastive_2x_seed1/pipeline --rounds
    0 --k 10 --seed 1 --teacher-steps 16000 --student-steps 16000 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro/pointmass/cpu_f100_contrastive_2x_seed1/pipeline/teacher
    dataset:=/work/main/data/repro/pointmass/demos_800pt_seed0 labels:=/work/main/data/repro/pointmass/labels/58eb93128d47_f100_seed1.yaml
    trials:=100 seeds:=1 out:=/work/main/data/repro/pointmass/cpu_f100_contrastive_2x_seed1/eval_teacher_100trials
    ns:=repro_6898_12
runner_git_commit: 1c7367e5b52f
updated: '2026-12-24T02:07:05Z'
dataset_key: 58eb93128d47
