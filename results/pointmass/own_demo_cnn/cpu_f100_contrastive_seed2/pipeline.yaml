status: complete
rounds: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_file: /work/main/data/repro_pm100_s2/pointmass/labels/144b72366a5c_f100_seed2.yaml
labelled_fraction: 1
seed: 2
git_commit: 2b33927fb5562cc97619a5cbf8ab73f325d5469f
updated: 2026-12-17T03:02:49Z
seconds_this_run: 663.308924994
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm100_s2/pointmass/cpu_f100_contrastive_seed2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 656.3389821730009
    tr_scores:
      1: 0.938125
      10: 0.9349125
      50: 0.9321424999999973
      100: 0.9316524999999978
      200: 0.9302049999999954
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 9ba608f1d94189dc
  labels_hash: e5bbbc9724700bfc
  config:
    env: pointmass
    phase: teacher
    seed: 2
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 8000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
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
      shared_frame_encoder: false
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
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
