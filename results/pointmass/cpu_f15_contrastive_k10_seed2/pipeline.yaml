status: complete
rounds: 1
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_file: /work/main/data/repro_pm15_s2/pointmass/labels/56320444e6c0_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: 0aaed999854fd9c363a8096a9a02800c57813ed6
updated: 2026-12-14T04:54:36Z
seconds_this_run: 1533.262400204
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/teacher/ckpt_004000
    step: 4000
    compute_seconds: 609.1122615200001
    tr_scores:
      1: 0.395
      10: 0.38468749999999574
      50: 0.3743324999999958
      100: 0.36815375000000405
      200: 0.3447812500000022
  - phase: relabel_round_1
    dir: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 3.675937891
    tr_scores:
      10: 0.3374001452432825
  - phase: student_1
    dir: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pm15_s2/pointmass/cpu_f15_contrastive_k10_seed2/pipeline/student_1/ckpt_004000
    step: 4000
    compute_seconds: 886.6332258590002
    tr_scores:
      1: 0.40075
      10: 0.391162499999998
      50: 0.37699750000000193
      100: 0.3677374999999997
      200: 0.34626062499999893
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 4000
  student_steps: 4000
  dataset_fingerprint: c2d0cea0c0d04d97
  labels_hash: 5b9a3d12e785eb16
  config:
    env: pointmass
    phase: teacher
    seed: 2
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 4000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    plot_script: ""
    model:
      frame_stack: 2
      image_size: 32
      conv_channels: [32, 64, 64, 128, 128]
      conv_strides: [2, 1, 2, 1, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: true
      group_norm: false
      coord_conv: false
      input_scale: 4
      film_zero_init: true
      demo_encoder: final_frame
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 0
      status_rows: 2
    loss:
      imitation: true
      contrastive_weight: 1
      temperature: 0.1
      self_supervised_weight: 0
      pseudo_pair_weight: 0.5
      augment:
        crop_scale_min: 0.6
        crop_scale_max: 1
        crop_ratio_min: 0.75
        crop_ratio_max: 1.3333333333333333
        hflip_prob: 0.5
        vflip_prob: 0.5
    optim:
      batch_size: 64
      pairs_per_task: 2
      samples_per_pair: 1
      ssl_batch_size: 32
      pseudo_batch_size: 32
      lr: 0.001
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
