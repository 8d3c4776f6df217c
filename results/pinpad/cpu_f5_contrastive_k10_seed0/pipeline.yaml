status: complete
rounds: 2
dataset_dir: /work/main/data/repro/pinpad/demos_100pt_seed0
dataset_fingerprint: d7a6bef7f2cd072e
labels_file: /work/main/data/repro/pinpad/labels/bd5d8d4906ad_f5_seed0.yaml
labelled_fraction: 0.05
seed: 0
git_commit: dbf4e8d92bbd17a145cd0a090a5d582371963d14
updated: 2026-12-13T22:19:15Z
seconds_this_run: 589.162745931
phases:
  - phase: teacher
    dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 768.9466841330026
    tr_scores:
      1: 0.3576666666666667
      10: 0.2666333333333381
      50: 0.18950666666666727
      100: 0.15815666666666625
      200: 0.12788333333333318
  - phase: relabel_round_1
    dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.590171737
    tr_scores:
      10: 0.2645701357466063
  - phase: student_1
    dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 528.4758080489997
    tr_scores:
      1: 0.5266666666666666
      10: 0.425466666666666
      50: 0.3239266666666671
      100: 0.2678233333333327
      200: 0.21148833333333394
  - phase: relabel_round_2
    dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 4.964662087
    tr_scores:
      10: 0.4515837104072398
  - phase: student_2
    dir: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro/pinpad/cpu_f5_contrastive_k10_seed0/pipeline/student_2/ckpt_003000
    step: 3000
    compute_seconds: 577.7499269470012
    tr_scores:
      1: 0.7283333333333334
      10: 0.6283666666666673
      50: 0.504053333333333
      100: 0.40743666666666567
      200: 0.29431000000000046
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: d7a6bef7f2cd072e
  labels_hash: 24b5691503b6a90e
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
      group_norm: false
      coord_conv: false
      demo_encoder: compositional
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 8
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
      warmup_steps: 100
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
