status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f30_seed2.yaml
labelled_fraction: 0.3
seed: 2
git_commit: 5c814f2a4bdb002bdb9fc805af1badad468ff0c8
updated: 2026-12-17T19:56:46Z
seconds_this_run: 3656.084982168
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm30_augself_s2/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm30_augself_s2/teacher/ckpt_008000
    step: 8000
    compute_seconds: 2373.4710267739965
    tr_scores:
      1: 0.8835
      10: 0.8730624999999858
      50: 0.8595874999999629
      100: 0.8531924999999614
      200: 0.8457724999999756
    validation_tr1: 0.8763888888888889
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm30_augself_s2/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 3.885380413
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/main/data/exp/pm30_augself_s2/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm30_augself_s2/student_1/ckpt_008000
    step: 8000
    compute_seconds: 2178.408573898001
    tr_scores:
      1: 0.880625
      10: 0.8714874999999876
      50: 0.8609399999999664
      100: 0.8560974999999678
      200: 0.8496143749999906
    validation_tr1: 0.8722222222222222
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: a9ad4a38e0fb0313
  labels_hash: 07a22fbbf115c5a0
  config:
    env: pointmass
    phase: teacher
    seed: 2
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
        noise_std: 0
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
