status: complete
rounds: 0
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_file: /work/main/data/repro_pm100_s1/pointmass/labels/56320444e6c0_f100_seed1.yaml
labelled_fraction: 1
seed: 1
git_commit: ac7358b6c19ffac3ef3c33f8ad169dd11cde4c9d
updated: 2026-12-14T03:43:34Z
seconds_this_run: 630.441829403
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm100_s1/pointmass/cpu_f100_contrastive_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm100_s1/pointmass/cpu_f100_contrastive_seed1/pipeline/teacher/ckpt_004000
    step: 4000
    compute_seconds: 610.2587085370003
    tr_scores:
      1: 0.981625
      10: 0.9801249999999999
      50: 0.9791174999999933
      100: 0.9777087499999829
      200: 0.975251249999988
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 4000
  student_steps: 4000
  dataset_fingerprint: c2d0cea0c0d04d97
  labels_hash: 940ab3b5c615cee7
  config:
    env: pointmass
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 4000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    plot_script: ""
    model:
      frame_stack: 2
      image_size: 32
      conv_channels: [32, 64, 64, 128, 128]
      conv_strides: [2, 1, 2, 1, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: true
      group_norm: false
      coord_conv: false
      input_scale: 4
      film_zero_init: true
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
