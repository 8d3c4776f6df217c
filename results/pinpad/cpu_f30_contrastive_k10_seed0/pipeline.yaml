status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/main/data/repro_pp30_0/pinpad/labels/149df7a479a4_f30_seed0.yaml
labelled_fraction: 0.3
seed: 0
git_commit: 0014ec595f4118a9d0455deb42de98a80a23f750
updated: 2026-12-22T10:01:36Z
seconds_this_run: 232.57491002
phases:
  - phase: teacher
    dir: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 97.1420089709998
    tr_scores:
      1: 0.9826666666666667
      10: 0.9810666666666673
      50: 0.9812266666666675
      100: 0.9567266666666484
      200: 0.48474999999997787
    validation_tr1: 0.9730769230769231
  - phase: relabel_round_1
    dir: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.251267232
    tr_scores:
      10: 0.978998778998779
  - phase: student_1
    dir: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 131.088418527
    tr_scores:
      1: 0.99
      10: 0.9873999999999999
      50: 0.9872533333333332
      100: 0.9672233333332941
      200: 0.486859999999974
    validation_tr1: 0.9884615384615385
selected:
  phase: student_1
  checkpoint: /work/main/data/repro_pp30_0/pinpad/cpu_f30_contrastive_k10_seed0/pipeline/student_1/ckpt_003000
  validation_tr1: 0.9884615384615385
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: 78f7b4d9f4f6d702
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
    init_checkpoint: ""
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
      warmup_steps: 100
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
