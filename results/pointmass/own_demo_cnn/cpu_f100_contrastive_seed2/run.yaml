run: cpu_f100_contrastive_seed2
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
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
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pm100_s2/pointmass/labels/144b72366a5c_f100_seed2.yaml
work_dir: /work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pm100/pointmass/labels/144b72366a5c_f100_seed2.yaml
    --out /work/main/data/repro_pm100/pointmass/cpu_f100_contrastive_seed2/pipeline
    --rounds 0 --k 10 --seed 2 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pm100_s2/pointmass/labels/144b72366a5c_f100_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/eval_teacher_100trials
    ns:=repro_31347_1
runner_git_commit: 2b33927fb556
updated: '2026-12-17T03:09:50Z'
dataset_key: 144b72366a5c
