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
dataset_dir: /tmp/ssosil_collection_bench
labels_file: /work/main/data/repro_pm100_s2/pointmass/labels/56320444e6c0_f100_seed2.yaml
work_dir: /work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /tmp/ssosil_collection_bench --labels /work/main/data/repro_pm100_s2/pointmass/labels/56320444e6c0_f100_seed2.yaml
    --out /work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/pipeline
    --rounds 0 --k 10 --seed 2 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/pipeline/teacher
    dataset:=/tmp/ssosil_collection_bench labels:=/work/main/data/repro_pm100_s2/pointmass/labels/56320444e6c0_f100_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/eval_teacher_100trials
    ns:=repro_25196_1
runner_git_commit: ac7358b6c19f
updated: '2026-12-14T03:45:18Z'
dataset_key: 56320444e6c0
