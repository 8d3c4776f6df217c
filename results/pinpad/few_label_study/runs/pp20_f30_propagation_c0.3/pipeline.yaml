status: complete
rounds: 2
dataset_dir: /work/main/data/main_job/pinpad/demos
dataset_fingerprint: db0bae3763a92155
labels_file: data/main_job/pinpad/labels.yaml
labelled_fraction: 0.3
seed: 0
git_commit: e26a7765e6280131d675b6fb031b91d4c1c8f1da-dirty
updated: 2026-12-17T04:41:06Z
seconds_this_run: 562.485443444
phases:
  - phase: teacher
    dir: /work/main/data/exp/pp20_f30_propagation_c0.3/teacher
    complete: true
    checkpoint: /work/main/data/exp/pp20_f30_propagation_c0.3/teacher/ckpt_002000
    step: 2000
    compute_seconds: 171.01649236100013
    tr_scores:
      1: 0.6333333333333333
      10: 0.5406666666666671
      50: 0.23096666666666646
      100: 0.14143333333333377
      200: 0.08325000000000017
  - phase: relabel_round_1
    dir: /work/main/data/exp/pp20_f30_propagation_c0.3/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.125056177
    tr_scores:
      5: 0.6376262626262627
  - phase: student_1
    dir: /work/main/data/exp/pp20_f30_propagation_c0.3/student_1
    complete: true
    checkpoint: /work/main/data/exp/pp20_f30_propagation_c0.3/student_1/ckpt_002000
    step: 2000
    compute_seconds: 172.38650545600035
    tr_scores:
      1: 0.785
      10: 0.7318333333333324
      50: 0.2954333333333339
      100: 0.16138333333333346
      200: 0.08911666666666647
  - phase: relabel_round_2
    dir: /work/main/data/exp/pp20_f30_propagation_c0.3/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 0.115000982
    tr_scores:
      5: 0.6617727025557368
  - phase: student_2
    dir: /work/main/data/exp/pp20_f30_propagation_c0.3/student_2
    complete: true
    checkpoint: /work/main/data/exp/pp20_f30_propagation_c0.3/student_2/ckpt_002000
    step: 2000
    compute_seconds: 215.49115128400013
    tr_scores:
      1: 0.7383333333333333
      10: 0.6883333333333336
      50: 0.29183333333333433
      100: 0.15978333333333375
      200: 0.0881083333333334
settings:
  k: 5
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: propagation
  min_confidence: 0.29999999999999999
  teacher_steps: 2000
  student_steps: 2000
  dataset_fingerprint: db0bae3763a92155
  labels_hash: db2a5a1b00389a61
  config:
    env: pinpad
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 2000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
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
      imitation: true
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
