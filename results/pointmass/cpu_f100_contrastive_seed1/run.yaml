run: cpu_f100_contrastive_seed1
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 1
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pmF1/pointmass/labels/6c3a39193f27_f100_seed1.yaml
work_dir: /work/main/data/repro_pmF1/pointmass/cpu_f100_contrastive_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pmF1/pointmass/labels/6c3a39193f27_f100_seed1.yaml
    --out /work/main/data/repro_pmF1/pointmass/cpu_f100_contrastive_seed1/pipeline
    --rounds 0 --k 10 --seed 1 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmF1/pointmass/cpu_f100_contrastive_seed1/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmF1/pointmass/labels/6c3a39193f27_f100_seed1.yaml
    trials:=100 seeds:=1 out:=/work/main/data/repro_pmF1/pointmass/cpu_f100_contrastive_seed1/eval_teacher_100trials
    ns:=repro_10751_1
runner_git_commit: ddeabbb92225
updated: '2026-12-18T05:12:10Z'
dataset_key: 6c3a39193f27
