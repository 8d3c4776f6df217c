run: cpu_f15_contrastive_k10_seed1
env: pointmass
scale: cpu
labelled_fraction: 0.15
variant: contrastive
config: src/ssosil_learning/config/pointmass.yaml
overrides: []
seed: 1
k: 10
steps: null
rounds: 1
methods:
  +Contrastive: teacher
  +Contrastive+Relabel: student_1
not_applicable: {}
iterative: false
held_out_tasks:
- 9
dataset_dir: /tmp/ssosil_collection_bench
labels_file: /work/main/data/repro_pm15_s1/pointmass/labels/56320444e6c0_f15_seed1.yaml
work_dir: /work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1
commands:
  pipeline: /work/main/devel/lib/ssosil_learning/pipeline --config src/ssosil_learning/config/pointmass.yaml
    --dataset /tmp/ssosil_collection_bench --labels /work/main/data/repro_pm15_s1/pointmass/labels/56320444e6c0_f15_seed1.yaml
    --out /work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/pipeline
    --rounds 1 --k 10 --seed 1 --set threads=1
  eval_teacher_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/pipeline/teacher
    dataset:=/tmp/ssosil_collection_bench labels:=/work/main/data/repro_pm15_s1/pointmass/labels/56320444e6c0_f15_seed1.yaml
    trials:=100 seeds:=1 out:=/work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/eval_teacher_100trials
    ns:=repro_32686_1
  eval_student_1_100trials: roslaunch ssosil eval.launch env:=pointmass checkpoint:=/work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/pipeline/student_1
    dataset:=/tmp/ssosil_collection_bench labels:=/work/main/data/repro_pm15_s1/pointmass/labels/56320444e6c0_f15_seed1.yaml
    trials:=100 seeds:=1 out:=/work/main/data/repro_pm15_s1/pointmass/cpu_f15_contrastive_k10_seed1/eval_student_1_100trials
    ns:=repro_32686_2
runner_git_commit: 0aaed999854f
updated: '2026-12-14T04:57:06Z'
dataset_key: 56320444e6c0
