status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: d60c6936aadc0163
labels_file: /work/main/data/exp/labels/pp100_f5_seed1.yaml
labelled_fraction: 0.05
seed: 1
git_commit: 9c5710f02a5f25d51bbe0dfba85877c916e94918
updated: 2026-12-18T03:34:36Z
seconds_this_run: 267.350400281
phases:
  - phase: teacher
    dir: /work/main/data/exp/pp5_warm_s1/teacher
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/teacher/ckpt_003000
    step: 3000
    compute_seconds: 931.8054459909981
    tr_scores:
      1: 0.7226666666666667
      10: 0.6386000000000018
      50: 0.529373333333334
      100: 0.4187566666666666
      200: 0.276756666666665
    validation_tr1: 0.6192307692307693
  - phase: relabel_round_1
    dir: /work/main/data/exp/pp5_warm_s1/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.378345881
    tr_scores:
      10: 0.6400904977375566
  - phase: student_1
    dir: /work/main/data/exp/pp5_warm_s1/student_1
    complete: true
    checkpoint: /work/main/data/exp/pp5_warm_s1/student_1/ckpt_003000
    step: 3000
    compute_seconds: 262.2181462580001
    tr_scores:
      1: 0.7843333333333333
      10: 0.7254666666666701
      50: 0.6447000000000016
      100: 0.5237633333333283
      200: 0.34546333333333307
    validation_tr1: 0.7346153846153847
selected:
  phase: student_1
  checkpoint: /work/main/data/exp/pp5_warm_s1/student_1/ckpt_003000
  validation_tr1: 0.7346153846153847
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: d60c6936aadc0163
  labels_hash: a738b04e142ebe44
  config:
    env: pinpad
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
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
