status: complete
rounds: 1
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_file: /work/main/data/repro_pp10_s2/pinpad/labels/5d18f2c4387c_f10_seed2.yaml
labelled_fraction: 0.1
seed: 2
git_commit: c28b9e5ebf0328ae5026a569b9ca61a137468c61
updated: 2026-12-17T09:16:01Z
seconds_this_run: 542.060217033
phases:
  - phase: teacher
    dir: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 211.3060094990003
    tr_scores:
      1: 0.9096666666666666
      10: 0.8945333333333356
      50: 0.8665866666666749
      100: 0.760726666666666
      200: 0.42068500000000214
    validation_tr1: 0.9153846153846154
  - phase: relabel_round_1
    dir: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.635098033
    tr_scores:
      10: 0.9040360873694206
  - phase: student_1
    dir: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pp10_s2/pinpad/cpu_f10_contrastive_k10_seed2/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 322.00018780700026
    tr_scores:
      1: 0.96
      10: 0.9440333333333341
      50: 0.9304466666666663
      100: 0.8709066666666705
      200: 0.4542216666666566
    validation_tr1: 0.9307692307692308
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: cba148744d09dfee
  labels_hash: 9098e4147d12c01e
  config:
    env: pinpad
    phase: teacher
    seed: 2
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
