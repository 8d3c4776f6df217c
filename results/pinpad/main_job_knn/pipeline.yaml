status: complete
rounds: 1
dataset_dir: /work/main/data/mj40_knn/demos
dataset_fingerprint: 0c3c3bc4f87e53b3
labels_file: /work/main/data/mj40_knn/labels.yaml
labelled_fraction: 0.15
seed: 0
git_commit: 615702fd6d0d6a972c6b022b61868d8958ea6eca
updated: 2026-12-17T06:42:05Z
seconds_this_run: 337.574687447
phases:
  - phase: teacher
    dir: /work/main/data/mj40_knn/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/mj40_knn/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 136.88409075300007
    tr_scores:
      1: 0.7358333333333333
      10: 0.6453333333333332
      50: 0.3807000000000001
      100: 0.23903333333333313
      200: 0.14552083333333346
  - phase: relabel_round_1
    dir: /work/main/data/mj40_knn/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.230628539
    tr_scores:
      10: 0.5975528364849834
  - phase: student_1
    dir: /work/main/data/mj40_knn/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/mj40_knn/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 195.06628901799928
    tr_scores:
      1: 0.7975
      10: 0.7574999999999974
      50: 0.5186999999999994
      100: 0.31262499999999915
      200: 0.17467083333333194
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 0c3c3bc4f87e53b3
  labels_hash: 4315b1277ddc381b
  config:
    env: pinpad
    phase: teacher
    seed: 0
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
