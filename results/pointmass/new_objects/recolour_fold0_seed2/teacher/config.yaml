env: pointmass
phase: teacher
seed: 2
threads: 1
device: cpu
precision: fp32
dataset_dir: /work/dm/pm/demos
labels_file: /work/main/results/pointmass/cpu_f100_contrastive_fold0_seed2/labels.yaml
robot_file: ""
run_dir: /work/h/runs/hue025s16k_fold0_seed2/pipeline/teacher
steps: 16000
checkpoint_every: 1000
keep_checkpoints: 0
log_every_seconds: 5
metrics_every: 10
resume: true
init_checkpoint: ""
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
  self_supervised_weight: 0
  pseudo_pair_weight: 0.5
  augment_labelled: false
  hue_rotation: 0.25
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
