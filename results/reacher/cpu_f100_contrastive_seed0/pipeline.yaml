status: complete
rounds: 0
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
dataset_fingerprint: 96b9d69f46cd10d5
labels_file: /work/rp3/reacher/labels/d58853919bcb_f100_seed0.yaml
labelled_fraction: 1
seed: 0
git_commit: 5513b3b77055621a3da5e5331a83ad1d418151f1
updated: 2026-12-24T16:17:29Z
seconds_this_run: 680.461255746
phases:
  - phase: teacher
    dir: /work/rp3/reacher/cpu_f100_contrastive_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/rp3/reacher/cpu_f100_contrastive_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 639.5322381940024
    tr_scores:
      1: 0.91
      10: 0.9066458333333397
      50: 0.8953958333333484
      100: 0.8841791666666652
      200: 0.8631697916666642
    validation_tr1: 0.92
selected:
  phase: teacher
  checkpoint: /work/rp3/reacher/cpu_f100_contrastive_seed0/pipeline/teacher/ckpt_008000
  validation_tr1: 0.92
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 96b9d69f46cd10d5
  labels_hash: f99b10f19e931b70
  config:
    env: reacher
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    precision: fp32
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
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
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
