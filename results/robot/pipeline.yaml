status: complete
rounds: 1
dataset_dir: /work/robot_run/demos
dataset_fingerprint: 6f93247a5a67de30
labels_file: /work/robot_run/demos/labels.yaml
labelled_fraction: 0.25
seed: 0
git_commit: e6f8e0b3f1fbf7b589c9a646647faa3b42fb4417-dirty
updated: 2026-12-23T15:03:30Z
seconds_this_run: 743.812953337
phases:
  - phase: teacher
    dir: /work/robot_run/runs/aug/teacher
    complete: true
    checkpoint: /work/robot_run/runs/aug/teacher/ckpt_008000
    step: 8000
    compute_seconds: 324.2201259069997
    tr_scores:
      1: 0.9666666666666667
      10: 0.9556666666666667
      50: 0.9487666666666706
      100: 0.941983333333341
      200: 0.5809458333333444
  - phase: relabel_round_1
    dir: /work/robot_run/runs/aug/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.177196307
    tr_scores:
      10: 0.9408888888888889
  - phase: student_1
    dir: /work/robot_run/runs/aug/student_1
    complete: true
    checkpoint: /work/robot_run/runs/aug/student_1/ckpt_008000
    step: 8000
    compute_seconds: 415.88315280800043
    tr_scores:
      1: 0.9791666666666666
      10: 0.974166666666666
      50: 0.967433333333336
      100: 0.9646500000000043
      200: 0.588275000000017
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  student_overrides: [loss.self_supervised_weight=0.05, loss.augment_labelled=false]
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 6f93247a5a67de30
  labels_hash: e49c4e7325f14212
  config:
    env: pointmass
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    robot_file: /work/main/src/ssosil_learning/config/robot_pointmass_twist.yaml
    run_dir: ""
    steps: 8000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    init_checkpoint: ""
    plot_script: ""
    model:
      frame_stack: 2
      image_size: 64
      conv_channels: [32, 32, 32, 32, 32]
      conv_strides: [2, 2, 2, 2, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: true
      shared_frame_encoder: true
      input_scale: 4
      film_zero_init: true
      conditioning: demo
      demo_encoder: final_frame
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 0
      status_rows: 2
    loss:
      contrastive_weight: 1
      temperature: 0.1
      self_supervised_weight: 0.5
      pseudo_pair_weight: 0.5
      augment_labelled: true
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
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 1e-04
