run: cpu_f15_aug_k10_seed0
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: aug
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
seed: 0
k: 10
steps: null
rounds: 3
methods:
  +Contrastive+Aug (tuned): teacher
  +Contrastive+Aug+Relabel (tuned): student_1
not_applicable: {}
iterative: true
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
work_dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
    --out /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline --rounds
    3 --k 10 --seed 0 --set loss.self_supervised_weight=0.5 --set loss.augment_labelled=true
    --set optim.weight_decay=1e-4 --student-set loss.self_supervised_weight=0.05 --student-set
    loss.augment_labelled=false --warm-start --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/eval_teacher_100trials
    ns:=repro_12154_1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/eval_student_1_100trials
    ns:=repro_12154_2
  eval_student_2_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_2
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/eval_student_2_100trials
    ns:=repro_16330_1
  eval_student_3_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_3
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/eval_student_3_100trials
    ns:=repro_16330_2
runner_git_commit: 0014ec595f41
updated: '2026-12-22T09:55:37Z'
dataset_key: 0e6dac772f18
