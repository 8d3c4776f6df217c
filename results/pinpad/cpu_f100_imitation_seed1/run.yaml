run: cpu_f100_imitation_seed1
env: pinpad
scale: cpu
labelled_fraction: 1.0
variant: imitation
config: src/ssosil_learning/config/pinpad.yaml
overrides:
- loss.contrastive_weight=0
seed: 1
k: 10
steps: null
rounds: 0
methods:
  Imitation: teacher
not_applicable: {}
iterative: false
fold: null
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro/pinpad/labels/149df7a479a4_f100_seed1.yaml
work_dir: /work/main/data/repro/pinpad/cpu_f100_imitation_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/main/data/repro/pinpad/labels/149df7a479a4_f100_seed1.yaml
    --out /work/main/data/repro/pinpad/cpu_f100_imitation_seed1/pipeline --rounds
    0 --k 10 --seed 1 --set loss.contrastive_weight=0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro/pinpad/cpu_f100_imitation_seed1/pipeline/teacher
    dataset:=/work/main/data/pp100/demos labels:=/work/main/data/repro/pinpad/labels/149df7a479a4_f100_seed1.yaml
    trials:=100 seeds:=1 out:=/work/main/data/repro/pinpad/cpu_f100_imitation_seed1/eval_teacher_100trials
    ns:=repro_3183_3
runner_git_commit: 27f27fc5507f
updated: '2026-12-24T00:02:03Z'
dataset_key: 149df7a479a4
