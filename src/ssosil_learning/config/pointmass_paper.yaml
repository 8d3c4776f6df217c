# Pointmass (semantic goal navigation) teacher with the paper's hyper-parameters
# (the method's): 64x64 frames, frame stack 2, 5-layer CNN, 3 FiLM blocks x 128 (GELU),
# final-frame demo encoder, InfoNCE weight 10 (tau 0.1), Adam lr 1e-3 with 4000 warm-up
# steps, 200k iterations. At ~13 it/s on 2 CPU cores this is ~4.5 hours; the CPU-scaled
# config/pointmass.yaml trains a useful teacher in minutes.
#
# Variants (the experiment protocol):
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
run_dir: runs/pointmass_paper_teacher
steps: 200000
checkpoint_every: 5000
keep_checkpoints: 5
log_every_seconds: 10
metrics_every: 50
resume: true
model:
  frame_stack: 2
  image_size: 64
  conv_channels: [32, 64, 64, 128, 128]
  conv_strides: [2, 2, 2, 1, 1]   # stride-2 first conv: stride 1 is very slow here
  feature_dim: 128
  embedding_dim: 64
  hidden: 128
  film_blocks: 3
  conv_film: false                # the paper conditions only the MLP
  demo_encoder: final_frame
loss:
  contrastive_weight: 10.0
  temperature: 0.1
  self_supervised_weight: 0.0     # 0.05 for +Aug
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
  warmup_steps: 4000
  cosine_decay: false
  grad_clip_norm: 0.0
  weight_decay: 0.0
