status: complete
rounds: 1
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/pairs_pairs_s0/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: [0, 6, 7, 8, 9, 10, 12, 17, 19, 20, 22]
seed: 0
git_commit: f485d35a4404f8f4c0c1befaa3006be5e924c40e-dirty
updated: 2026-12-24T21:38:30Z
seconds_this_run: 227.989886222
phases:
  - phase: teacher
    dir: /work/al/runs/pairs_pairs_s0/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/pairs_pairs_s0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 94.41388902199982
    tr_scores:
      1: 0.236
      10: 0.13383333333333428
      50: 0.1001000000000011
      100: 0.0880100000000007
      200: 0.07576499999999979
    validation_tr1: 0.16923076923076924
  - phase: relabel_round_1
    dir: /work/al/runs/pairs_pairs_s0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.308315451
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/pairs_pairs_s0/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/pairs_pairs_s0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 129.11540305199986
    tr_scores:
      1: 0.9576666666666667
      10: 0.9384666666666687
      50: 0.9032666666666723
      100: 0.7786700000000073
      200: 0.4389116666666632
    validation_tr1: 0.9384615384615385
selected:
  phase: student_1
  checkpoint: /work/al/runs/pairs_pairs_s0/pipeline/student_1/ckpt_003000
  by: last phase
  validation_tr1: 0.9384615384615385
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
  labels_hash: b4145b1e62db287d
  config:
    env: pinpad
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    precision: fp32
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
