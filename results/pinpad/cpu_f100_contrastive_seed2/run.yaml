run: cpu_f100_contrastive_seed2
env: pinpad
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 2
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable:
  +Contrastive+Relabel: no unlabelled demos at 100 %
iterative: false
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_ppB/pinpad/labels/5d18f2c4387c_f100_seed2.yaml
work_dir: /work/main/data/repro_ppB/pinpad/cpu_f100_contrastive_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/main/data/repro_ppB/pinpad/labels/5d18f2c4387c_f100_seed2.yaml
    --out /work/main/data/repro_ppB/pinpad/cpu_f100_contrastive_seed2/pipeline --rounds
    0 --k 10 --seed 2 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro_ppB/pinpad/cpu_f100_contrastive_seed2/pipeline/teacher
    dataset:=/work/main/data/pp100/demos labels:=/work/main/data/repro_ppB/pinpad/labels/5d18f2c4387c_f100_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_ppB/pinpad/cpu_f100_contrastive_seed2/eval_teacher_100trials
    ns:=repro_8700_3
runner_git_commit: a8599999f1b1-dirty
updated: '2026-12-17T05:25:55Z'
dataset_key: 5d18f2c4387c
