status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_file: /work/main/data/repro_ppX/pinpad/labels/5d18f2c4387c_f10_seed0.yaml
labelled_fraction: 0.1
seed: 0
git_commit: 8765248a4d677c6fb368e46e8ce723a5d6fdd4d6
updated: 2026-12-17T06:25:22Z
seconds_this_run: 489.195982122
phases:
  - phase: teacher
    dir: /work/main/data/repro_ppX/pinpad/cpu_f10_contrastive_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_ppX/pinpad/cpu_f10_contrastive_k10_seed0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 189.87038286500007
    tr_scores:
      1: 0.9103333333333333
      10: 0.899300000000004
      50: 0.8824600000000086
      100: 0.7940466666666627
      200: 0.4329533333333354
  - phase: relabel_round_1
    dir: /work/main/data/repro_ppX/pinpad/cpu_f10_contrastive_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.541088513
    tr_scores:
      10: 0.8961538461538462
  - phase: student_1
    dir: /work/main/data/repro_ppX/pinpad/cpu_f10_contrastive_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_ppX/pinpad/cpu_f10_contrastive_k10_seed0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 292.5262545179999
    tr_scores:
      1: 0.9433333333333334
      10: 0.9283666666666668
      50: 0.9177266666666674
      100: 0.8540333333333548
      200: 0.45737166666666745
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: cba148744d09dfee
  labels_hash: 4eb766b0bbf9f34e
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
