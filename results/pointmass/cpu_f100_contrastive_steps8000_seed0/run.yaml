run: cpu_f100_contrastive_steps8000_seed0
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 0
k: 10
steps: 8000
rounds: 0
methods:
  +Contrastive: teacher
not_applicable:
  +Contrastive+Relabel: no unlabelled demos at 100 %
iterative: false
held_out_tasks:
- 9
dataset_dir: /tmp/ssosil_collection_bench
labels_file: /work/main/data/repro_pm100_8k/pointmass/labels/56320444e6c0_f100_seed0.yaml
work_dir: /work/main/data/repro_pm100_8k/pointmass/cpu_f100_contrastive_steps8000_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /tmp/ssosil_collection_bench --labels /work/main/data/repro_pm100_8k/pointmass/labels/56320444e6c0_f100_seed0.yaml
    --out /work/main/data/repro_pm100_8k/pointmass/cpu_f100_contrastive_steps8000_seed0/pipeline
    --rounds 0 --k 10 --seed 0 --teacher-steps 8000 --student-steps 8000 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm100_8k/pointmass/cpu_f100_contrastive_steps8000_seed0/pipeline/teacher
    dataset:=/tmp/ssosil_collection_bench labels:=/work/main/data/repro_pm100_8k/pointmass/labels/56320444e6c0_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pm100_8k/pointmass/cpu_f100_contrastive_steps8000_seed0/eval_teacher_100trials
    ns:=repro_15010_1
runner_git_commit: 2f73a85f08c6-dirty
updated: '2026-12-14T01:13:47Z'
dataset_key: 56320444e6c0
