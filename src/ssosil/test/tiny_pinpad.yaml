# A tiny pinpad teacher for the evaluation system test (eval.test): one task, so z does not
# have to do anything, and 300 steps of a small CNN learn it (measured: 72 % success at 400
# steps against 0 % for random actions).
env: pinpad
phase: teacher
seed: 0
threads: 1
steps: 300
checkpoint_every: 0
resume: false
plot_script: none
model:
  frame_stack: 1
  image_size: 16
  conv_channels: [16, 16, 16, 16, 16]
  conv_strides: [2, 1, 1, 1, 1]
  feature_dim: 64
  embedding_dim: 16
  hidden: 64
  film_blocks: 2
  conv_film: false
  demo_encoder: final_frame
loss:
  imitation: true
  contrastive_weight: 0.0
optim:
  batch_size: 32
  lr: 3.0e-3
  warmup_steps: 20
  cosine_decay: true
  grad_clip_norm: 1.0
