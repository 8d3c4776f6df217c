# A tiny pointmass model for the robot walk-through's system test (robot.test): it has to
# train on Twist demos and drive the stand-in, not to succeed.
env: pointmass
phase: teacher
seed: 0
threads: 1
steps: 20
checkpoint_every: 0
resume: false
plot_script: none
model:
  frame_stack: 2
  image_size: 16
  conv_channels: [8, 8, 8, 8, 8]
  conv_strides: [2, 2, 1, 1, 1]
  feature_dim: 16
  embedding_dim: 8
  hidden: 16
optim:
  batch_size: 8
  warmup_steps: 2
