# Pointmass teacher, scaled to train a useful policy on 2 CPU cores in minutes. Where it
# departs from the paper (config/pointmass_paper.yaml), and why (PLATFORM.md, "Learning
# budget", measured on a prototype of this task):
# - 32x32 frames instead of 64x64: 64x64 learned no faster and costs ~4x the convolutions.
# - FiLM inside the policy CNN (z modulates the last 3 conv layers on the policy pass): the
#   policy otherwise drives to *an* object long before it uses z to pick the right one;
#   conv-FiLM reached 90 % success at 2000 it where MLP-only FiLM plateaued at 65-74 %.
# - Gradient clipping at norm 1.0 and cosine lr decay: without them InfoNCE spikes made
#   success collapse twice in a 4000-step run.
# - Centred pixels scaled by 4 and FiLM layers started at the identity: with neither, the
#   imitation loss sat at the predict-the-mean level for all 4000 steps and the policy
#   output a constant; measured on 60,000 frames with the task given (imitation only), the
#   error on the first 8 steps of an episode fell from 0.63 to 0.19 in 1000 steps with
#   both, vs 0.43 (FiLM init only) and 0.63 (neither).
# - InfoNCE weight 1 instead of 10: the measured fix used 1; retrieval still reached TR@1
#   = 1.0 within ~500 steps.
# - 4000 steps with a 200-step warm-up instead of 200k with 4000 (the same 2-5 % share).
#
# Variants (DESIGN.md):
#   Imitation:          --set loss.contrastive_weight=0
#   +Contrastive:       this file
#   +Contrastive+Aug:   --set loss.self_supervised_weight=0.05
env: pointmass
phase: teacher
seed: 0
threads: 2
device: cpu
dataset_dir: data/pointmass
labels_file: data/pointmass/labels.yaml
run_dir: runs/pointmass_teacher
steps: 4000
checkpoint_every: 500
keep_checkpoints: 0
log_every_seconds: 5
metrics_every: 10
resume: true
model:
  frame_stack: 2
  image_size: 32                  # frames are downscaled once (INTER_AREA) when loaded
  conv_channels: [32, 64, 64, 128, 128]
  conv_strides: [2, 1, 2, 1, 1]   # 32 -> 16 -> 16 -> 8 -> 8 -> 8; stride-2 first conv
  feature_dim: 128
  embedding_dim: 64
  hidden: 128
  film_blocks: 3
  conv_film: true
  input_scale: 4.0                # centred pixels x 4 (see the list above)
  film_zero_init: true            # FiLM starts at the identity (see the list above)
  demo_encoder: final_frame
loss:
  imitation: true
  contrastive_weight: 1.0
  temperature: 0.1
  self_supervised_weight: 0.0     # 0.05 for +Aug (paper weight)
  pseudo_pair_weight: 0.5         # student only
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
