status: stopped
rounds: 4
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: cba148744d09dfee
labels_file: /work/main/data/repro_ppA/pinpad/labels/5d18f2c4387c_f5_seed0.yaml
labelled_fraction: 0.05
seed: 0
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f
updated: 2026-12-17T08:18:29Z
seconds_this_run: 2794.133025672
phases:
  - phase: teacher
    dir: /work/main/data/exp/pp5_rounds_s0/teacher
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s0/teacher/ckpt_003000
    step: 3000
    compute_seconds: 258.96176008100014
    tr_scores:
      1: 0.6996666666666667
      10: 0.6158666666666665
      50: 0.49720666666666535
      100: 0.3775633333333315
      200: 0.25231000000000003
    validation_tr1: 0.6153846153846154
  - phase: relabel_round_1
    dir: /work/main/data/exp/pp5_rounds_s0/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.834046097
    tr_scores:
      10: 0.6215384615384615
  - phase: student_1
    dir: /work/main/data/exp/pp5_rounds_s0/student_1
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s0/student_1/ckpt_003000
    step: 3000
    compute_seconds: 401.5093089440002
    tr_scores:
      1: 0.82
      10: 0.7717000000000047
      50: 0.6922400000000042
      100: 0.5577833333333296
      200: 0.35397499999999316
    validation_tr1: 0.7884615384615384
  - phase: relabel_round_2
    dir: /work/main/data/exp/pp5_rounds_s0/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 3.360491125
    tr_scores:
      10: 0.7692760180995475
  - phase: student_2
    dir: /work/main/data/exp/pp5_rounds_s0/student_2
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s0/student_2/ckpt_003000
    step: 3000
    compute_seconds: 1169.4384978369972
    tr_scores:
      1: 0.8813333333333333
      10: 0.8515666666666701
      50: 0.8067533333333421
      100: 0.6719633333333214
      200: 0.4002150000000006
    validation_tr1: 0.8730769230769231
  - phase: relabel_round_3
    dir: /work/main/data/exp/pp5_rounds_s0/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.711607272
    tr_scores:
      10: 0.8518099547511312
  - phase: student_3
    dir: /work/main/data/exp/pp5_rounds_s0/student_3
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s0/student_3/ckpt_003000
    step: 3000
    compute_seconds: 1546.9471923100027
    tr_scores:
      1: 0.9176666666666666
      10: 0.8990333333333335
      50: 0.8687266666666698
      100: 0.7549366666666668
      200: 0.42520666666666906
    validation_tr1: 0.9346153846153846
  - phase: relabel_round_4
    dir: /work/main/data/exp/pp5_rounds_s0/relabel_round_4
    complete: true
    step: 0
    compute_seconds: 2.526976956
    tr_scores:
      10: 0.8985972850678733
  - phase: student_4
    dir: /work/main/data/exp/pp5_rounds_s0/student_4
    complete: false
    checkpoint: /work/main/data/exp/pp5_rounds_s0/student_4/ckpt_000078
    step: 78
    compute_seconds: 0
    tr_scores:
      {}
stopped_by_rule: ""
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: cba148744d09dfee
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
      augment_pseudo_demos: false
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
