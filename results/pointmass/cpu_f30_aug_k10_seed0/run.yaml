run: cpu_f30_aug_k10_seed0
env: pointmass
scale: cpu
labelled_fraction: 0.3
variant: aug
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
seed: 0
k: 10
steps: null
rounds: 1
methods:
  +Contrastive+Aug (tuned): teacher
  +Contrastive+Aug+Relabel (tuned): student_1
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pm30_0/pointmass/labels/2ba483694c10_f30_seed0.yaml
work_dir: /work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pm30_0/pointmass/labels/2ba483694c10_f30_seed0.yaml
    --out /work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/pipeline --rounds
    1 --k 10 --seed 0 --set loss.self_supervised_weight=0.5 --set loss.augment_labelled=true
    --set optim.weight_decay=1e-4 --student-set loss.self_supervised_weight=0.05 --student-set
    loss.augment_labelled=false --warm-start --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pm30_0/pointmass/labels/2ba483694c10_f30_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/eval_teacher_100trials
    ns:=repro_18817_1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/pipeline/student_1
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pm30_0/pointmass/labels/2ba483694c10_f30_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pm30_0/pointmass/cpu_f30_aug_k10_seed0/eval_student_1_100trials
    ns:=repro_18817_2
runner_git_commit: 637d3cf9e5a9
updated: '2026-12-22T01:47:05Z'
dataset_key: 2ba483694c10
