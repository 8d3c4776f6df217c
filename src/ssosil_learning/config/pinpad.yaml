# Pinpad teacher, scaled to 2 CPU cores. Where it departs from the paper
# (config/pinpad_paper.yaml), and why (measured on this CPU; results/REPORT.md):
# - Compositional demo encoder instead of one transformer pass: z = [z1, z2], z1 from the
#   frames up to the first pad press (found from the status bar rows 14-15, no labels),
#   z2 from the final frame with the status bar blanked, one shared transformer. With a
#   single transformer, held-out pad pairs stayed at 0-2 % success whatever regularisation
#   was tried; the compositional split reached 63-68 % held-out, 100 % train.
# - lr 1e-3 with a 100-step warm-up, cosine decay and gradient clipping at 1.0 instead of
#   3e-4 for 60k steps: the prototype reached 96-98 % training-task success from 2000 it.
# - 3000 steps instead of 60k; InfoNCE weight 1 instead of 10 (as for pointmass).
# - Narrower CNN (32 channels in every layer, paper-scale: 32-64-64-64-64): at 8x8 feature
#   maps 64-channel convolutions are slow here.
# - One token per demo segment (max_demo_frames 1): z1 from the frame of the first press, z2
#   from the final frame, the two frames that decide the task. With up to 8 frames per
#   segment the encoder could tell the few labelled demos apart by their start frames and
#   paths instead of their pads. Measured (20 demos per task, task 29 held out, 2000 steps,
#   1 thread, 100 + 100 trials): all labelled 96 % train / 84 % held-out in 124 s of
#   training, against 94 % / 20 % in 375 s with 8 tokens; 30 % labelled 21 % / 10 % against
#   4 % / 3 %.
#
# Variants: +Contrastive (this file); +Contrastive+Relabel is the student stage.
env: pinpad
phase: teacher
seed: 0
threads: 2
device: cpu
precision: fp32   # bf16 / auto: 1.25x faster on one thread, 1.14x on two (README, "bf16")
dataset_dir: data/pinpad
labels_file: data/pinpad/labels.yaml
run_dir: runs/pinpad_teacher
steps: 3000
checkpoint_every: 500
keep_checkpoints: 0
log_every_seconds: 5
metrics_every: 10
resume: true
model:
  frame_stack: 1                  # one pixel per cell plus the status bar: a frame is Markov
  image_size: 16
  conv_channels: [32, 32, 32, 32, 32]
  conv_strides: [2, 1, 1, 1, 1]   # 16 -> 8 -> 8 ...; stride-2 first conv: stride 1 is very slow here
  feature_dim: 128
  embedding_dim: 64               # z1: 32, z2: 32
  hidden: 128
  film_blocks: 3
  conv_film: false
  demo_encoder: compositional
  transformer_layers: 2
  transformer_heads: 2
  d_model: 64
  max_demo_frames: 1               # the segment's last frame: where the agent pressed
  status_rows: 2
loss:
  contrastive_weight: 1.0
  temperature: 0.1
  self_supervised_weight: 0.0
  pseudo_pair_weight: 0.5
optim:
  batch_size: 64
  pseudo_batch_size: 32
  lr: 1.0e-3
  warmup_steps: 100
  cosine_decay: true
  grad_clip_norm: 1.0
  weight_decay: 0.0
