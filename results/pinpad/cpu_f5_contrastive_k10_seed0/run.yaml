run: cpu_f5_contrastive_k10_seed0
env: pinpad
scale: cpu
labelled_fraction: 0.05
variant: contrastive
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 0
k: 10
steps: null
rounds: 1
methods:
  +Contrastive: teacher
  +Contrastive+Relabel: student_1
not_applicable: {}
iterative: false
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/repro/pinpad/demos_100pt_seed0
labels_file: /work/main/data/repro/pinpad/labels/bd5d8d4906ad_f5_seed0.yaml
work_dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/repro/pinpad/demos_100pt_seed0 --labels /work/main/data/repro/pinpad/labels/bd5d8d4906ad_f5_seed0.yaml
    --out /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline --rounds
    1 --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/teacher
    dataset:=/work/main/data/repro/pinpad/demos_100pt_seed0 labels:=/work/main/data/repro/pinpad/labels/bd5d8d4906ad_f5_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/eval_teacher_100trials
    ns:=repro_11817_12
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_1
    dataset:=/work/main/data/repro/pinpad/demos_100pt_seed0 labels:=/work/main/data/repro/pinpad/labels/bd5d8d4906ad_f5_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/eval_student_1_100trials
    ns:=repro_11817_13
runner_git_commit: 3e8123efd617-dirty
updated: '2026-12-13T22:08:26Z'
dataset_key: bd5d8d4906ad
