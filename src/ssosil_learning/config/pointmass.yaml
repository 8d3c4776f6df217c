# Pointmass teacher, scaled to train a useful policy on one CPU core in minutes. Where it
# departs from the paper (config/pointmass_paper.yaml), and why (measured closed loop with
# scripts/screen.sh and the reproduction runner, 100 + 100 trials; results/REPORT.md):
# - Five 3x3 stride-2 convolutions of 32 channels on 64x64 frames (64 -> 32 -> 16 -> 8 ->
#   4 -> 4), as the method's first public prototype used: several times fewer FLOPs than
#   32-64-64-128-128, so many more samples fit into the same minutes.
# - One CNN for the policy and the demo encoder (model.shared_frame_encoder: true, the
#   paper's). A demo encoder with a CNN of its own learned faster on 200 demos per task (79 %
#   vs 60 % training-task success at 8000 steps) and reached 99 % on two of three seeds on
#   800 per task, but on the third its InfoNCE loss never left chance (33 %); the shared
#   CNN, trained by imitation too, started on every seed tried (800 per task: 89 / 96 / 94 %).
# - FiLM inside the policy CNN (z modulates the last 3 conv layers on the policy pass).
# - Gradient clipping at norm 1.0 and cosine lr decay: without them InfoNCE spikes made
#   success collapse.
# - Centred pixels scaled by 4 and FiLM layers started at the identity: with neither, the
#   imitation loss sat at the predict-the-mean level and the policy output a constant.
# - InfoNCE weight 1 instead of 10: at 10 the imitation loss was 0.28 vs 0.11 at step 2000.
# - 8000 steps with a 200-step warm-up instead of 200k with 4000.
#
# Variants:
#   Imitation:          --set loss.contrastive_weight=0
#   +Contrastive:       this file
#   +Contrastive+Aug:   --set loss.self_supervised_weight=0.05
#   Oracle (the bound): --set loss.contrastive_weight=0 --set model.conditioning=task
env: pointmass
phase: teacher
seed: 0
threads: 1
device: cpu
precision: fp32   # bf16 / auto: 1.45x faster on one thread, 1.14x on two (README, "bf16")
dataset_dir: data/pointmass
labels_file: data/pointmass/labels.yaml
run_dir: runs/pointmass_teacher
steps: 8000
checkpoint_every: 1000
keep_checkpoints: 0
log_every_seconds: 5
metrics_every: 10
resume: true
model:
  frame_stack: 2
  image_size: 64
  conv_channels: [32, 32, 32, 32, 32]
  conv_strides: [2, 2, 2, 2, 1]   # 64 -> 32 -> 16 -> 8 -> 4 -> 4
  feature_dim: 128
  embedding_dim: 64
  hidden: 128
  film_blocks: 3
  conv_film: true
  shared_frame_encoder: true      # see the list above
  input_scale: 4.0                # centred pixels x 4 (see the list above)
  film_zero_init: true            # FiLM starts at the identity (see the list above)
  conditioning: demo
  demo_encoder: final_frame
loss:
  contrastive_weight: 1.0
  temperature: 0.1
  self_supervised_weight: 0.0     # 0.05 for +Aug (paper weight)
  pseudo_pair_weight: 0.5         # student only
  augment_labelled: false         # labelled conditioning demos as augmented views (README)
  augment:
    crop_scale_min: 0.6
    crop_scale_max: 1.0
    hflip_prob: 0.5
    vflip_prob: 0.5
optim:
  batch_size: 64
  ssl_batch_size: 32
  pseudo_batch_size: 32
  lr: 1.0e-3
  warmup_steps: 200
  cosine_decay: true
  min_lr_ratio: 0.0
  grad_clip_norm: 1.0
  weight_decay: 0.0
