status: complete
rounds: 0
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/folds/pinpad/labels/149df7a479a4_f100_fold0_seed2.yaml
labelled_fraction: 1
seed: 2
git_commit: a90eea6e1e18a9db5631bd4eca5b91a52aa01481
updated: 2026-12-24T05:41:49Z
seconds_this_run: 101.011383573
phases:
  - phase: teacher
    dir: /work/folds/pinpad/cpu_f100_contrastive_fold0_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/folds/pinpad/cpu_f100_contrastive_fold0_seed2/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 98.77959199200018
    tr_scores:
      1: 0.997
      10: 0.9976
      50: 0.9974200000000002
      100: 0.9867133333332728
      200: 0.49401666666663624
    validation_tr1: 0.9846153846153847
selected:
  phase: teacher
  checkpoint: /work/folds/pinpad/cpu_f100_contrastive_fold0_seed2/pipeline/teacher/ckpt_003000
  validation_tr1: 0.9846153846153847
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: fcf70992fe2e41ef
  config:
    env: pinpad
    phase: teacher
    seed: 2
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
    run_dir: ""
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
