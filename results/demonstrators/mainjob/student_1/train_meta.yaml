step: 3000
seed: 1
dataset_fingerprint: c5933088102b4df9
labels_file: /work/main/data/main_job/pinpad/labels.yaml
git_commit: 20acf310f6be9fa9c2fbedd90ccc12d75ee35203
compute_seconds: 101.99241786799992
created: 2026-12-24T20:03:06Z
torch_version: 1.13.0
io:
  image_size: 16
  action_dim: 1
  discrete: true
  num_classes: 5
  num_tasks: 0
config:
  env: pinpad
  phase: student_1
  seed: 1
  threads: 2
  device: cpu
  precision: fp32
  dataset_dir: /work/main/data/main_job/pinpad/demos
  labels_file: /work/main/data/main_job/pinpad/labels.yaml
  robot_file: ""
  run_dir: /work/main/data/main_job/pinpad/pipeline/student_1
  steps: 3000
  checkpoint_every: 500
  keep_checkpoints: 0
  log_every_seconds: 5
  metrics_every: 10
  resume: true
  init_checkpoint: ""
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
    contrastive_weight: 1
    temperature: 0.1
    self_supervised_weight: 0
    pseudo_pair_weight: 0.5
    augment_labelled: false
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
    warmup_steps: 100
    cosine_decay: true
    min_lr_ratio: 0
    grad_clip_norm: 1
    weight_decay: 0
