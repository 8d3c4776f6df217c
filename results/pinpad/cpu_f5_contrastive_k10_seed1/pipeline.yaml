status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_file: /work/main/data/repro_ppA/pinpad/labels/5d18f2c4387c_f5_seed1.yaml
labelled_fraction: 0.05
seed: 1
git_commit: 059a7f5bf44faf5c9b71a256cfe1eab5d6ed7765-dirty
updated: 2026-12-17T05:46:14Z
seconds_this_run: 844.418756286
phases:
  - phase: teacher
    dir: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 297.7280920499994
    tr_scores:
      1: 0.7226666666666667
      10: 0.6386000000000018
      50: 0.529373333333334
      100: 0.4187566666666666
      200: 0.276756666666665
  - phase: relabel_round_1
    dir: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.209667767
    tr_scores:
      10: 0.6400904977375566
  - phase: student_1
    dir: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_ppA/pinpad/cpu_f5_contrastive_k10_seed1/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 532.7287731840003
    tr_scores:
      1: 0.829
      10: 0.760066666666671
      50: 0.6837133333333371
      100: 0.5625599999999912
      200: 0.36271333333333494
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: cba148744d09dfee
  labels_hash: a738b04e142ebe44
  config:
    env: pinpad
    phase: teacher
    seed: 1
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
