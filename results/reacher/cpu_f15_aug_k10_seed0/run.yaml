run: cpu_f15_aug_k10_seed0
env: reacher
scale: cpu
labelled_fraction: 0.15
variant: aug
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
- loss.self_supervised_weight=0.5
- loss.augment_labelled=true
- optim.weight_decay=1e-4
seed: 0
k: 10
steps: null
rounds: 1
methods:
  +Contrastive+Aug+Relabel (tuned): student_1
not_applicable: {}
iterative: false
fold: null
held_out_tasks:
- 6
- 11
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
labels_file: /work/reacherproto2/reacher/labels/79cb48ca87a4_f15_seed0.yaml
work_dir: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/scene.yaml
    --dataset /work/reacherproto2/reacher/demos_400pt_seed0 --labels /work/reacherproto2/reacher/labels/79cb48ca87a4_f15_seed0.yaml
    --out /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline --rounds 1 --k
    10 --seed 0 --set env=reacher --set loss.self_supervised_weight=0.5 --set loss.augment_labelled=true
    --set optim.weight_decay=1e-4 --student-set loss.self_supervised_weight=0.05 --student-set
    loss.augment_labelled=false --warm-start --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=reacher scene:=/work/main/src/ssosil_sim/scenes/reacher.yaml
    checkpoint:=/work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/student_1
    dataset:=/work/reacherproto2/reacher/demos_400pt_seed0 labels:=/work/reacherproto2/reacher/labels/79cb48ca87a4_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/eval_student_1_100trials
    ns:=repro_29025_10
runner_git_commit: 9ecd64e67de8
updated: '2026-12-24T15:17:44Z'
dataset_key: 79cb48ca87a4
