run: cpu_f100_imitation_steps1000_seed0
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: imitation
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.contrastive_weight=0
seed: 0
k: 10
steps: 1000
rounds: 0
methods:
  Imitation: teacher
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /tmp/ssosil_collection_bench
labels_file: /work/main/data/repro_imitation2/pointmass/labels/56320444e6c0_f100_seed0.yaml
work_dir: /work/main/data/repro_imitation2/pointmass/cpu_f100_imitation_steps1000_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /tmp/ssosil_collection_bench --labels /work/main/data/repro_imitation2/pointmass/labels/56320444e6c0_f100_seed0.yaml
    --out /work/main/data/repro_imitation2/pointmass/cpu_f100_imitation_steps1000_seed0/pipeline
    --rounds 0 --k 10 --seed 0 --teacher-steps 1000 --student-steps 1000 --set loss.contrastive_weight=0
    --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_imitation2/pointmass/cpu_f100_imitation_steps1000_seed0/pipeline/teacher
    dataset:=/tmp/ssosil_collection_bench labels:=/work/main/data/repro_imitation2/pointmass/labels/56320444e6c0_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_imitation2/pointmass/cpu_f100_imitation_steps1000_seed0/eval_teacher_100trials
    ns:=repro_17975_1
runner_git_commit: 305b1614564f-dirty
updated: '2026-12-14T00:54:01Z'
dataset_key: 56320444e6c0
