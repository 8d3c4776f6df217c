run: cpu_f100_contrastive_seed0
env: reacher
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
seed: 0
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable: {}
iterative: false
fold: null
held_out_tasks:
- 6
- 11
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
labels_file: /work/reacherproto2/reacher/labels/79cb48ca87a4_f100_seed0.yaml
work_dir: /work/reacherproto2/reacher/cpu_f100_contrastive_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/scene.yaml
    --dataset /work/reacherproto2/reacher/demos_400pt_seed0 --labels /work/reacherproto2/reacher/labels/79cb48ca87a4_f100_seed0.yaml
    --out /work/reacherproto2/reacher/cpu_f100_contrastive_seed0/pipeline --rounds
    0 --k 10 --seed 0 --set env=reacher --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=reacher scene:=/work/main/src/ssosil_sim/scenes/reacher.yaml
    checkpoint:=/work/reacherproto2/reacher/cpu_f100_contrastive_seed0/pipeline/teacher
    dataset:=/work/reacherproto2/reacher/demos_400pt_seed0 labels:=/work/reacherproto2/reacher/labels/79cb48ca87a4_f100_seed0.yaml
    trials:=100 seeds:=0 out:=/work/reacherproto2/reacher/cpu_f100_contrastive_seed0/eval_teacher_100trials
    ns:=repro_29025_7
runner_git_commit: 9ecd64e67de8
updated: '2026-12-24T15:16:29Z'
dataset_key: 79cb48ca87a4
