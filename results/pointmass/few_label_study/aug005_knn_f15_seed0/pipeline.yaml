status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_file: /work/main/data/repro_pmD/pointmass/labels/144b72366a5c_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: 4b4de2580053f5be603c72bc1dc828ce6fd4daa8-dirty
updated: 2026-12-17T07:54:01Z
seconds_this_run: 3307.28144926
phases:
  - phase: teacher
    dir: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1226.5393330270022
    tr_scores:
      1: 0.591
      10: 0.5591625000000052
      50: 0.5384975000000081
      100: 0.5267587500000023
      200: 0.5090137499999995
  - phase: relabel_round_1
    dir: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 3.152083423
    tr_scores:
      10: 0.5477487291212781
  - phase: student_1
    dir: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pmD/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 2057.521921884995
    tr_scores:
      1: 0.680625
      10: 0.648337500000002
      50: 0.630810000000004
      100: 0.6217062500000061
      200: 0.6067712500000015
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 9ba608f1d94189dc
  labels_hash: a33c0942f947f6c9
  config:
    env: pointmass
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 8000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    plot_script: ""
    model:
      frame_stack: 2
      image_size: 64
      conv_channels: [32, 32, 32, 32, 32]
      conv_strides: [2, 2, 2, 2, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: true
      shared_frame_encoder: true
      input_scale: 4
      film_zero_init: true
      conditioning: demo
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
      self_supervised_weight: 0.05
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
