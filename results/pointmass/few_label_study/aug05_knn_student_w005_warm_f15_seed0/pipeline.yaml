status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: bb9da307abf27e5af4ad5dfef2800a63956bd885
updated: 2026-12-18T06:03:20Z
seconds_this_run: 3593.542091692
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_t05s005warm_s0/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_aug05self_s0/teacher/ckpt_008000
    step: 8000
    compute_seconds: 2434.949045620994
    tr_scores:
      1: 0.814625
      10: 0.7965249999999876
      50: 0.7825974999999724
      100: 0.7773624999999783
      200: 0.7718062499999927
    validation_tr1: 0.8361111111111111
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm15_t05s005warm_s0/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 4.780099787
    tr_scores:
      10: 0.8378721859114016
  - phase: student_1
    dir: /work/main/data/exp/pm15_t05s005warm_s0/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_1/ckpt_008000
    step: 8000
    compute_seconds: 2477.8175141639904
    tr_scores:
      1: 0.844625
      10: 0.8272749999999816
      50: 0.8174324999999661
      100: 0.8131449999999779
      200: 0.8091575000000021
    validation_tr1: 0.8777777777777778
  - phase: relabel_round_2
    dir: /work/main/data/exp/pm15_t05s005warm_s0/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.648612438
    tr_scores:
      10: 0.8748910675381264
  - phase: student_2
    dir: /work/main/data/exp/pm15_t05s005warm_s0/student_2
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_2/ckpt_008000
    step: 8000
    compute_seconds: 1573.348697416997
    tr_scores:
      1: 0.86
      10: 0.8483124999999838
      50: 0.8383049999999677
      100: 0.8348362499999739
      200: 0.8315974999999804
    validation_tr1: 0.8833333333333333
  - phase: relabel_round_3
    dir: /work/main/data/exp/pm15_t05s005warm_s0/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.712452218
    tr_scores:
      10: 0.8959513435003631
  - phase: student_3
    dir: /work/main/data/exp/pm15_t05s005warm_s0/student_3
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_3/ckpt_008000
    step: 8000
    compute_seconds: 3574.2738475300093
    tr_scores:
      1: 0.866875
      10: 0.8569749999999858
      50: 0.8500699999999688
      100: 0.8470474999999741
      200: 0.8441543749999731
    validation_tr1: 0.9166666666666666
selected:
  phase: student_3
  checkpoint: /work/main/data/exp/pm15_t05s005warm_s0/student_3/ckpt_008000
  validation_tr1: 0.9166666666666666
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: a9ad4a38e0fb0313
  labels_hash: a33c0942f947f6c9
  config:
    env: pointmass
    phase: teacher
    seed: 0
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
      self_supervised_weight: 0.05
      pseudo_pair_weight: 0.5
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
