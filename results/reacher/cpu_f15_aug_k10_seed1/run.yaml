run: cpu_f15_aug_k10_seed1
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
seed: 1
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
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
labels_file: /work/rp3s1/reacher/labels/d58853919bcb_f15_seed1.yaml
work_dir: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/scene.yaml
    --dataset /work/rp3/reacher/demos_400pt_seed0 --labels /work/rp3s1/reacher/labels/d58853919bcb_f15_seed1.yaml
    --out /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline --rounds 1 --k 10 --seed
    1 --set env=reacher --set loss.self_supervised_weight=0.5 --set loss.augment_labelled=true
    --set optim.weight_decay=1e-4 --student-set loss.self_supervised_weight=0.05 --student-set
    loss.augment_labelled=false --warm-start --set threads=1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=reacher scene:=/work/main/src/ssosil_sim/scenes/reacher.yaml
    checkpoint:=/work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/student_1 dataset:=/work/rp3/reacher/demos_400pt_seed0
    labels:=/work/rp3s1/reacher/labels/d58853919bcb_f15_seed1.yaml trials:=100 seeds:=1
    out:=/work/rp3s1/reacher/cpu_f15_aug_k10_seed1/eval_student_1_100trials ns:=repro_17889_4
runner_git_commit: 5513b3b77055
updated: '2026-12-24T17:09:17Z'
dataset_key: d58853919bcb
