run: cpu_f30_self_k10_seed2
env: pinpad
scale: cpu
labelled_fraction: 0.3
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
held_out_tasks:
- 5
- 11
- 18
- 24
dataset_dir: /work/main/data/pp100/demos
labels_file: /work/main/data/repro_pp30_2/pinpad/labels/149df7a479a4_f30_seed2.yaml
work_dir: /work/main/data/repro_pp30_2/pinpad/cpu_f30_self_k10_seed2
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pinpad.yaml
    --dataset /work/main/data/pp100/demos --labels /work/main/data/repro_pp30_2/pinpad/labels/149df7a479a4_f30_seed2.yaml
    --out /work/main/data/repro_pp30_2/pinpad/cpu_f30_self_k10_seed2/pipeline --rounds
    1 --k 10 --seed 2 --selection self --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pinpad checkpoint:=/work/main/data/repro_pp30_2/pinpad/cpu_f30_self_k10_seed2/pipeline/student_1
    dataset:=/work/main/data/pp100/demos labels:=/work/main/data/repro_pp30_2/pinpad/labels/149df7a479a4_f30_seed2.yaml
    trials:=100 seeds:=2 out:=/work/main/data/repro_pp30_2/pinpad/cpu_f30_self_k10_seed2/eval_student_1_100trials
    ns:=repro_19134_3
runner_git_commit: 419e3af99e80
updated: '2026-12-22T10:16:33Z'
dataset_key: 149df7a479a4
