# Pinpad (sequential goal navigation) teacher with the paper's hyper-parameters
# (the method's): 16x16 frames, 5-layer CNN per frame, bidirectional transformer over the
# frame tokens plus a class token (2 layers, 2 heads), 3 FiLM blocks x 128, InfoNCE weight
# 10 (tau 0.1), lr 3e-4, 60k iterations. The paper gives no warm-up for pinpad: none here.
# The CPU-scaled config/pinpad.yaml departs from this (compositional encoder, clipping,
# cosine decay, fewer steps) and says why.
#
# Variants: +Contrastive (this file); +Contrastive+Relabel is the student stage.
env: pinpad
phase: teacher
seed: 0
threads: 2
device: cpu
dataset_dir: data/pinpad
labels_file: data/pinpad/labels.yaml
run_dir: runs/pinpad_paper_teacher
steps: 60000
checkpoint_every: 2000
keep_checkpoints: 5
log_every_seconds: 10
metrics_every: 50
resume: true
model:
  frame_stack: 1                  # one pixel per cell plus the status bar: a frame is Markov
  image_size: 16
  conv_channels: [32, 64, 64, 64, 64]
  conv_strides: [2, 1, 1, 1, 1]   # stride-2 first conv: stride 1 is very slow here
  feature_dim: 128
  embedding_dim: 64
  hidden: 128
  film_blocks: 3
  conv_film: false
  demo_encoder: transformer
  transformer_layers: 2
  transformer_heads: 2
  d_model: 64
  max_demo_frames: 0              # every frame is a token
loss:
  contrastive_weight: 10.0
  temperature: 0.1
  self_supervised_weight: 0.0
  pseudo_pair_weight: 0.5
optim:
  batch_size: 64
  pseudo_batch_size: 32
  lr: 3.0e-4
  warmup_steps: 0
  cosine_decay: false
  grad_clip_norm: 0.0
  weight_decay: 0.0
