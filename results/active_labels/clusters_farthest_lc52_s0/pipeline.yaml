status: complete
rounds: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/clusters_farthest_lc52_s0/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: [0, 1, 6, 7, 13, 14, 19, 21, 23, 27, 29]
seed: 0
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
updated: 2026-12-25T01:59:36Z
seconds_this_run: 672.445721761
phases:
  - phase: teacher
    dir: /work/al/runs/clusters_farthest_lc52_s0/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 182.52016991100004
    tr_scores:
      1: 0.23966666666666667
      10: 0.1381333333333349
      50: 0.10304666666666722
      100: 0.08981666666666747
      200: 0.07482499999999999
    validation_tr1: 0.18461538461538463
  - phase: relabel_round_1
    dir: /work/al/runs/clusters_farthest_lc52_s0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.335392714
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/clusters_farthest_lc52_s0/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 226.48355670099926
    tr_scores:
      1: 0.9713333333333334
      10: 0.9577000000000009
      50: 0.9333733333333404
      100: 0.8236766666666724
      200: 0.45925166666666245
    validation_tr1: 0.9653846153846154
  - phase: relabel_round_2
    dir: /work/al/runs/clusters_farthest_lc52_s0/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 0.522144857
    tr_scores:
      10: 1
  - phase: student_2
    dir: /work/al/runs/clusters_farthest_lc52_s0/pipeline/student_2
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s0/pipeline/student_2/ckpt_003000
    step: 3000
    compute_seconds: 251.2849832719994
    tr_scores:
      1: 0.9783333333333334
      10: 0.9743000000000004
      50: 0.9705000000000035
      100: 0.9349833333333304
      200: 0.4772866666666596
    validation_tr1: 0.9653846153846154
selected:
  phase: student_2
  checkpoint: /work/al/runs/clusters_farthest_lc52_s0/pipeline/student_2/ckpt_003000
  by: last phase
  validation_tr1: 0.9653846153846154
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 52
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: 327968eed81d5988
  config:
    env: pinpad
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    precision: fp32
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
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
