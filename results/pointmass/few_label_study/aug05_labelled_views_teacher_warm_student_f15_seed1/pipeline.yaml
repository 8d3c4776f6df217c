status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 7958a72ab4907e09e308a2429b5b8351f31a4fba
updated: 2026-12-18T08:55:12Z
seconds_this_run: 1956.065312236
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s1/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_w05_auglab_s1/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1183.3771266400051
    tr_scores:
      1: 0.911125
      10: 0.89701249999999
      50: 0.8812549999999644
      100: 0.8731562499999593
      200: 0.8631606249999638
    validation_tr1: 0.9486111111111111
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s1/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 4.366020297
    tr_scores:
      10: 0.9507806826434277
  - phase: student_1
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s1/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s1/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1946.4405727079932
    tr_scores:
      1: 0.940625
      10: 0.9278124999999906
      50: 0.9129824999999658
      100: 0.9053924999999599
      200: 0.8976037499999627
    validation_tr1: 0.9819444444444444
selected:
  phase: student_1
  checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s1/student_1/ckpt_008000
  validation_tr1: 0.9819444444444444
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
  dataset_fingerprint: a9ad4a38e0fb0313
  labels_hash: fee14827a763bfa9
  config:
    env: pointmass
    phase: teacher
    seed: 1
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
      weight_decay: 0
