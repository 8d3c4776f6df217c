status: complete
rounds: 0
dataset_dir: /work/main/data/repro/pointmass/demos_800pt_seed0
dataset_fingerprint: 368751acdbe76340
labels_file: /work/folds10/pointmass/labels/58eb93128d47_f100_fold9_seed0.yaml
labelled_fraction: 1
seed: 0
git_commit: a90eea6e1e18a9db5631bd4eca5b91a52aa01481
updated: 2026-12-24T05:59:11Z
seconds_this_run: 343.597173009
phases:
  - phase: teacher
    dir: /work/folds10/pointmass/cpu_f100_contrastive_fold9_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/folds10/pointmass/cpu_f100_contrastive_fold9_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 336.3580778719997
    tr_scores:
      1: 0.956125
      10: 0.9492625000000039
      50: 0.9423224999999982
      100: 0.9391587499999854
      200: 0.9348468749999848
    validation_tr1: 0.9569444444444445
selected:
  phase: teacher
  checkpoint: /work/folds10/pointmass/cpu_f100_contrastive_fold9_seed0/pipeline/teacher/ckpt_008000
  validation_tr1: 0.9569444444444445
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
  labels_hash: 06452f38247c4829
  config:
    env: pointmass
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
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
