run: cpu_f15_aug_k10_seed2
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: aug
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.self_supervised_weight=0.05
seed: 2
k: 10
steps: null
rounds: 1
methods:
  +Contrastive+Aug: teacher
  +Contrastive+Aug+Relabel: student_1
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pmF/pointmass/labels/144b72366a5c_f15_seed2.yaml
work_dir: /work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pmF/pointmass/labels/144b72366a5c_f15_seed2.yaml
    --out /work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/pipeline --rounds
    1 --k 10 --seed 2 --set loss.self_supervised_weight=0.05 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmF/pointmass/labels/144b72366a5c_f15_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/eval_teacher_100trials
    ns:=repro_15121_1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/pipeline/student_1
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmF/pointmass/labels/144b72366a5c_f15_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pmF/pointmass/cpu_f15_aug_k10_seed2/eval_student_1_100trials
    ns:=repro_15121_2
runner_git_commit: 7ad2b31c8728-dirty
updated: '2026-12-17T09:05:21Z'
dataset_key: 144b72366a5c
