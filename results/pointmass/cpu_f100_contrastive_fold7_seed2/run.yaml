run: cpu_f100_contrastive_fold7_seed2
env: pointmass
scale: cpu
labelled_fraction: 1.0
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 2
k: 10
steps: null
rounds: 0
methods:
  +Contrastive: teacher
not_applicable: {}
iterative: false
fold: 7
held_out_tasks:
- 7
dataset_dir: /work/main/data/repro/pointmass/demos_800pt_seed0
labels_file: /work/folds10b/pointmass/labels/58eb93128d47_f100_fold7_seed2.yaml
work_dir: /work/folds10b/pointmass/cpu_f100_contrastive_fold7_seed2
commands:
  pipeline: /work/clone2/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/repro/pointmass/demos_800pt_seed0 --labels /work/folds10b/pointmass/labels/58eb93128d47_f100_fold7_seed2.yaml
    --out /work/folds10b/pointmass/cpu_f100_contrastive_fold7_seed2/pipeline --rounds
    0 --k 10 --seed 2 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/folds10b/pointmass/cpu_f100_contrastive_fold7_seed2/pipeline/teacher
    dataset:=/work/main/data/repro/pointmass/demos_800pt_seed0 labels:=/work/folds10b/pointmass/labels/58eb93128d47_f100_fold7_seed2.yaml
    trials:=100 seeds:=2 out:=/work/folds10b/pointmass/cpu_f100_contrastive_fold7_seed2/eval_teacher_100trials
    ns:=repro_25171_18
runner_git_commit: 0a27680a763e
updated: '2026-12-24T09:35:47Z'
dataset_key: 58eb93128d47
