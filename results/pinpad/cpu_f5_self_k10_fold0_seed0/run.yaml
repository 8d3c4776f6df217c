run: cpu_f5_self_k10_fold0_seed0
env: pinpad
scale: cpu
labelled_fraction: 0.05
variant: self
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 0
k: 10
steps: null
rounds: 1
methods:
  +Contrastive+Self-pairs: student_1
not_applicable: {}
iterative: false
fold: 0
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/folds/pinpad/labels/149df7a479a4_f5_fold0_seed0.yaml
work_dir: /work/folds/pinpad/cpu_f5_self_k10_fold0_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/folds/pinpad/labels/149df7a479a4_f5_fold0_seed0.yaml
    --out /work/folds/pinpad/cpu_f5_self_k10_fold0_seed0/pipeline --rounds 1 --k 10
    --seed 0 --selection self --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/folds/pinpad/cpu_f5_self_k10_fold0_seed0/pipeline/student_1
    dataset:=/work/main/data/pp100/demos labels:=/work/folds/pinpad/labels/149df7a479a4_f5_fold0_seed0.yaml
    trials:=100 seeds:=0 out:=/work/folds/pinpad/cpu_f5_self_k10_fold0_seed0/eval_student_1_100trials
    ns:=repro_19503_1
runner_git_commit: a90eea6e1e18
updated: '2026-12-24T06:05:11Z'
dataset_key: 149df7a479a4
