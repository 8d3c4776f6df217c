status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/folds/pinpad/labels/149df7a479a4_f5_fold1_seed0.yaml
labelled_fraction: 0.05
seed: 0
git_commit: a90eea6e1e18a9db5631bd4eca5b91a52aa01481
updated: 2026-12-24T06:01:02Z
seconds_this_run: 244.241556023
phases:
  - phase: teacher
    dir: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 112.61345603899996
    tr_scores:
      1: 0.7533333333333333
      10: 0.6802333333333365
      50: 0.5496133333333313
      100: 0.4068833333333323
      200: 0.2642733333333329
    validation_tr1: 0.6461538461538462
  - phase: relabel_round_1
    dir: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.355607798
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 125.93088057899965
    tr_scores:
      1: 0.9696666666666667
      10: 0.9542666666666686
      50: 0.9374066666666725
      100: 0.8543566666666746
      200: 0.4642733333333337
    validation_tr1: 0.9769230769230769
selected:
  phase: student_1
  checkpoint: /work/folds/pinpad/cpu_f5_self_k10_fold1_seed0/pipeline/student_1/ckpt_003000
  validation_tr1: 0.9769230769230769
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: b11157ff85b348d4
  config:
    env: pinpad
    phase: teacher
    seed: 0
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
