run: cpu_f100_oracle_seed0
env: pinpad
scale: cpu
labelled_fraction: 1.0
variant: oracle
config: src/ssosil_learning/config/pinpad.yaml
overrides:
- loss.contrastive_weight=0
- model.conditioning=task
seed: 0
k: 10
steps: null
rounds: 0
methods:
  Oracle: teacher
not_applicable: {}
iterative: false
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_ppO/pinpad/labels/149df7a479a4_f100_seed0.yaml
work_dir: /work/main/data/repro_ppO/pinpad/cpu_f100_oracle_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/main/data/repro_ppO/pinpad/labels/149df7a479a4_f100_seed0.yaml
    --out /work/main/data/repro_ppO/pinpad/cpu_f100_oracle_seed0/pipeline --rounds
    0 --k 10 --seed 0 --set loss.contrastive_weight=0 --set model.conditioning=task
    --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro_ppO/pinpad/cpu_f100_oracle_seed0/pipeline/teacher
    dataset:=/work/main/data/pp100/demos labels:=/work/main/data/repro_ppO/pinpad/labels/149df7a479a4_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_ppO/pinpad/cpu_f100_oracle_seed0/eval_teacher_100trials
    ns:=repro_12184_1
runner_git_commit: e21e850f6c21
updated: '2026-12-22T07:51:30Z'
dataset_key: 149df7a479a4
