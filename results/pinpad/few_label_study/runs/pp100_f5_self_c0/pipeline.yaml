status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_file: data/pp100/labels_f0.05.yaml
labelled_fraction: 0.05
seed: 0
git_commit: a8599999f1b1b5daf952496f4a10a36b5f452897
updated: 2026-12-17T04:51:57Z
seconds_this_run: 276.474512869
phases:
  - phase: teacher
    dir: /work/main/data/exp/pp100_f5_self_c0/teacher
    complete: true
    checkpoint: /work/main/data/exp/pp100_f5_teacher/teacher/ckpt_003000
    step: 3000
    compute_seconds: 239.3211608570003
    tr_scores:
      1: 0.7516666666666667
      10: 0.6887000000000025
      50: 0.5635533333333314
      100: 0.42541666666666683
      200: 0.2754583333333325
  - phase: relabel_round_1
    dir: /work/main/data/exp/pp100_f5_self_c0/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.92177494
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/main/data/exp/pp100_f5_self_c0/student_1
    complete: true
    checkpoint: /work/main/data/exp/pp100_f5_self_c0/student_1/ckpt_003000
    step: 3000
    compute_seconds: 273.63415345299944
    tr_scores:
      1: 0.977
      10: 0.9717333333333336
      50: 0.9619000000000048
      100: 0.9023066666666637
      200: 0.4751583333333258
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: cba148744d09dfee
  labels_hash: a08a81c0cd17ffef
  config:
    env: pinpad
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 3000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    plot_script: ""
    model:
      frame_stack: 1
      image_size: 16
      conv_channels: [32, 32, 32, 32, 32]
      conv_strides: [2, 1, 1, 1, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: false
      shared_frame_encoder: true
      input_scale: 1
      film_zero_init: false
      conditioning: demo
      demo_encoder: compositional
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 1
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
      warmup_steps: 100
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
