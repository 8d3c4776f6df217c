run: cpu_f15_contrastive_k10_seed0
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 0
k: 10
steps: null
rounds: 2
methods:
  +Contrastive: teacher
  +Contrastive+Relabel: student_1
not_applicable: {}
iterative: true
held_out_tasks:
- 9
dataset_dir: /work/main/data/pm800
labels_file: /work/main/data/repro_pmD/pointmass/labels/144b72366a5c_f15_seed0.yaml
work_dir: /work/main/data/repro_pmD/pointmass/cpu_f15_contrastive_k10_seed0
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /work/main/data/pm800 --labels /work/main/data/repro_pmD/pointmass/labels/144b72366a5c_f15_seed0.yaml
    --out /work/main/data/repro_pmD/pointmass/cpu_f15_contrastive_k10_seed0/pipeline
    --rounds 2 --k 10 --seed 0 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmB/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmB/pointmass/labels/144b72366a5c_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pmB/pointmass/cpu_f15_contrastive_k10_seed0/eval_teacher_100trials
    ns:=repro_11041_1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pmB/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/student_1
    dataset:=/work/main/data/pm800 labels:=/work/main/data/repro_pmB/pointmass/labels/144b72366a5c_f15_seed0.yaml
    trials:=100 seeds:=0 out:=/work/main/data/repro_pmB/pointmass/cpu_f15_contrastive_k10_seed0/eval_student_1_100trials
    ns:=repro_11041_2
runner_git_commit: 4b4de2580053
updated: '2026-12-17T06:58:01Z'
dataset_key: 144b72366a5c
