status: complete
rounds: 0
dataset_dir: /work/dm/pm/demos
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/results/pointmass/cpu_f100_contrastive_fold5_seed2/labels.yaml
labelled_fraction: 1
labels_used:
  labelled: 6480
  validation: 0
  validation_read_by: none
  total: 6480
  training_demos: 7200
  fraction: 0.9
  unpaired_tasks: []
seed: 2
git_commit: 733a8d9b182d3910dbb440f7dabd6fe5b4b8cc0c
updated: 2026-12-25T09:30:52Z
seconds_this_run: 968.647887868
phases:
  - phase: teacher
    dir: /work/h/runs/hue025s16k_fold5_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/h/runs/hue025s16k_fold5_seed2/pipeline/teacher/ckpt_016000
    step: 16000
    compute_seconds: 959.5296790309975
    tr_scores:
      1: 0.986875
      10: 0.9860249999999976
      50: 0.9851249999999913
      100: 0.9846274999999912
      200: 0.9838787499999918
    validation_tr1: 0.9666666666666667
selected:
  phase: teacher
  checkpoint: /work/h/runs/hue025s16k_fold5_seed2/pipeline/teacher/ckpt_016000
  by: last phase
  validation_tr1: 0.9666666666666667
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: knn
  min_confidence: 0
  label_clusters: 0
  teacher_steps: 16000
  student_steps: 16000
  dataset_fingerprint: 368751acdbe76340
  labels_hash: b0d4d34552db096b
  config:
    env: pointmass
    phase: teacher
    seed: 2
    threads: 2
    device: cpu
    precision: fp32
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
    run_dir: ""
    steps: 16000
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
      hue_rotation: 0.25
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
