run: cpu_f5_self_k10_fold1_seed2
env: pinpad
scale: cpu
labelled_fraction: 0.05
variant: self
config: src/ssosil_learning/config/pinpad.yaml
overrides: []
seed: 2
k: 10
steps: null
rounds: 1
methods:
  +Contrastive+Self-pairs: student_1
not_applicable: {}
iterative: false
fold: 1
held_out_tasks:
- 2
- 9
- 16
- 27
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/folds/pinpad/labels/149df7a479a4_f5_fold1_seed2.yaml
work_dir: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/folds/pinpad/labels/149df7a479a4_f5_fold1_seed2.yaml
    --out /work/folds/pinpad/cpu_f5_self_k10_fold1_seed2/pipeline --rounds 1 --k 10
    --seed 2 --selection self --set threads=2
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/folds/pinpad/cpu_f5_self_k10_fold1_seed2/pipeline/student_1
    dataset:=/work/main/data/pp100/demos labels:=/work/folds/pinpad/labels/149df7a479a4_f5_fold1_seed2.yaml
    trials:=100 seeds:=2 out:=/work/folds/pinpad/cpu_f5_self_k10_fold1_seed2/eval_student_1_100trials
    ns:=repro_20740_5
runner_git_commit: 3f6faa6c573f
updated: '2026-12-24T06:26:29Z'
dataset_key: 149df7a479a4
