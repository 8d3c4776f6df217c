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
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pmF2/pointmass/labels/6c3a39193f27_f100_seed2.yaml
work_dir: /work/main/data/repro_pmF2/pointmass/cpu_f100_contrastive_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pmF2/pointmass/labels/6c3a39193f27_f100_seed2.yaml
    --out /work/main/data/repro_pmF2/pointmass/cpu_f100_contrastive_seed2/pipeline
    --rounds 0 --k 10 --seed 2 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmF2/pointmass/cpu_f100_contrastive_seed2/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmF2/pointmass/labels/6c3a39193f27_f100_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pmF2/pointmass/cpu_f100_contrastive_seed2/eval_teacher_100trials
    ns:=repro_10241_1
runner_git_commit: 9f2a1c2566ff
updated: '2026-12-18T04:50:22Z'
dataset_key: 6c3a39193f27
