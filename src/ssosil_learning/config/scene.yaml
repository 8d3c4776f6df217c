# Teacher of a scene env (a task file of ssosil_sim, e.g. scenes/reacher.yaml): the pointmass
# recipe (config/pointmass.yaml says why each setting is what it is), except:
# - The demo encoder has a CNN of its own (model.shared_frame_encoder: false). On the reacher
#   (400 demos per task, 100 % labels, 8000 steps, seed 0, 100 closed-loop trials) a shared
#   CNN imitated its demos 2-3x worse (action MSE 0.029 vs 0.011: the InfoNCE phase pulls
#   the shared features away from the policy's) and succeeded in 54 % of training-task
#   trials vs 76 % (the oracle, told the task: 77 %). Watch its InfoNCE loss: on the
#   pointmass one seed in three never left chance with a CNN of its own.
# `env` is the scene file's name: train.launch env:=NAME sets it, the train tool takes
# --set env=NAME.
#
# Variants: as for the pointmass (Imitation, +Contrastive+Aug, Oracle).
env: scene
phase: teacher
seed: 0
threads: 1
device: cpu
precision: fp32
dataset_dir: data/scene
labels_file: data/scene/labels.yaml
run_dir: runs/scene_teacher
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
  shared_frame_encoder: false     # see the list above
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
