run: cpu_f100_contrastive_seed0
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
not_applicable:
  +Contrastive+Relabel: no unlabelled demos at 100 %
iterative: false
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/repro/pinpad/demos_100pt_seed0
labels_file: /work/main/data/repro/pinpad/labels/bd5d8d4906ad_f100_seed0.yaml
work_dir: /work/main/data/repro/pinpad/cpu_f100_contrastive_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/repro/pinpad/demos_100pt_seed0 --labels /work/main/data/repro/pinpad/labels/bd5d8d4906ad_f100_seed0.yaml
    --out /work/main/data/repro/pinpad/cpu_f100_contrastive_seed0/pipeline --rounds
    0 --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro/pinpad/cpu_f100_contrastive_seed0/pipeline/teacher
    dataset:=/work/main/data/repro/pinpad/demos_100pt_seed0 labels:=/work/main/data/repro/pinpad/labels/bd5d8d4906ad_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro/pinpad/cpu_f100_contrastive_seed0/eval_teacher_100trials
    ns:=repro_11817_11
runner_git_commit: 3e8123efd617-dirty
updated: '2026-12-13T22:07:55Z'
dataset_key: bd5d8d4906ad
