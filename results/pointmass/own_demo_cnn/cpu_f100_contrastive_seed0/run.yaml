run: cpu_f100_contrastive_seed0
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
not_applicable:
  +Contrastive+Relabel: no unlabelled demos at 100 %
iterative: false
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pm100/pointmass/labels/144b72366a5c_f100_seed0.yaml
work_dir: /work/main/data/repro_pm100/pointmass/cpu_f100_contrastive_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pm100/pointmass/labels/144b72366a5c_f100_seed0.yaml
    --out /work/main/data/repro_pm100/pointmass/cpu_f100_contrastive_seed0/pipeline
    --rounds 0 --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm100/pointmass/cpu_f100_contrastive_seed0/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pm100/pointmass/labels/144b72366a5c_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pm100/pointmass/cpu_f100_contrastive_seed0/eval_teacher_100trials
    ns:=repro_32119_1
runner_git_commit: 2b33927fb556
updated: '2026-12-17T02:58:47Z'
dataset_key: 144b72366a5c
