run: cpu_f100_oracle_seed1
env: reacher
scale: cpu
labelled_fraction: 1.0
variant: oracle
config: src/ssosil_learning/config/scene.yaml
overrides:
- env=reacher
- loss.contrastive_weight=0
- model.conditioning=task
seed: 1
k: 10
steps: null
rounds: 0
methods:
  Oracle: teacher
not_applicable: {}
iterative: false
fold: null
held_out_tasks:
- 6
- 11
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
labels_file: /work/rp3s1/reacher/labels/d58853919bcb_f100_seed1.yaml
work_dir: /work/rp3s1/reacher/cpu_f100_oracle_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/scene.yaml
    --dataset /work/rp3/reacher/demos_400pt_seed0 --labels /work/rp3s1/reacher/labels/d58853919bcb_f100_seed1.yaml
    --out /work/rp3s1/reacher/cpu_f100_oracle_seed1/pipeline --rounds 0 --k 10 --seed
    1 --set env=reacher --set loss.contrastive_weight=0 --set model.conditioning=task
    --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=reacher scene:=/work/main/src/ssosil_sim/scenes/reacher.yaml
    checkpoint:=/work/rp3s1/reacher/cpu_f100_oracle_seed1/pipeline/teacher dataset:=/work/rp3/reacher/demos_400pt_seed0
    labels:=/work/rp3s1/reacher/labels/d58853919bcb_f100_seed1.yaml trials:=100 seeds:=1
    out:=/work/rp3s1/reacher/cpu_f100_oracle_seed1/eval_teacher_100trials ns:=repro_17889_2
runner_git_commit: 5513b3b77055
updated: '2026-12-24T17:08:38Z'
dataset_key: d58853919bcb
