status: complete
rounds: 0
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_file: data/repro_pm100/pointmass/labels/56320444e6c0_f100_seed0.yaml
labelled_fraction: 1
seed: 0
git_commit: 44ad9131c068d7a59484aafa3fec2a63f1121de9
updated: 2026-12-14T04:08:50Z
seconds_this_run: 1345.129678317
phases:
  - phase: teacher
    dir: /work/main/data/pm100_64/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/pm100_64/pipeline/teacher/ckpt_004000
    step: 4000
    compute_seconds: 1328.4588721820016
    tr_scores:
      1: 0.981625
      10: 0.9797624999999975
      50: 0.9752699999999954
      100: 0.9711562499999888
      200: 0.9638943749999935
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 4000
  student_steps: 4000
  dataset_fingerprint: c2d0cea0c0d04d97
  labels_hash: 06452f38247c4829
  config:
    env: pointmass
    phase: teacher
    seed: 0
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
      image_size: 64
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
