teacher_from: cpu_f15_aug_k10_seed2
run: cpu_f15_aug_k200_seed2
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: aug
config: src/ssosil_learning/config/pointmass.yaml
overrides:
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
seed: 2
k: 200
steps: null
rounds: 3
methods: {}
not_applicable: {}
iterative: true
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
work_dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
    --out /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline --rounds
    3 --k 200 --seed 2 --set loss.self_supervised_weight=0.5 --set loss.augment_labelled=true
    --set optim.weight_decay=1e-4 --student-set loss.self_supervised_weight=0.05 --student-set
    loss.augment_labelled=false --warm-start --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_1
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/eval_student_1_100trials
    ns:=repro_693_1
  eval_student_2_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_2
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/eval_student_2_100trials
    ns:=repro_693_2
  eval_student_3_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_3
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/eval_student_3_100trials
    ns:=repro_693_3
runner_git_commit: 6b9b2060cd13
updated: '2026-12-22T13:13:50Z'
dataset_key: 0e6dac772f18
