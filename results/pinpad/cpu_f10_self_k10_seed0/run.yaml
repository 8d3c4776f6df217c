run: cpu_f10_self_k10_seed0
env: pinpad
scale: cpu
labelled_fraction: 0.1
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
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_ppY/pinpad/labels/5d18f2c4387c_f10_seed0.yaml
work_dir: /work/main/data/repro_ppY/pinpad/cpu_f10_self_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/main/data/repro_ppY/pinpad/labels/5d18f2c4387c_f10_seed0.yaml
    --out /work/main/data/repro_ppY/pinpad/cpu_f10_self_k10_seed0/pipeline --rounds
    1 --k 10 --seed 0 --selection self --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro_ppY/pinpad/cpu_f10_self_k10_seed0/pipeline/student_1
    dataset:=/work/main/data/pp100/demos labels:=/work/main/data/repro_ppY/pinpad/labels/5d18f2c4387c_f10_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_ppY/pinpad/cpu_f10_self_k10_seed0/eval_student_1_100trials
    ns:=repro_22309_1
runner_git_commit: 8765248a4d67
updated: '2026-12-17T06:27:01Z'
dataset_key: 5d18f2c4387c
