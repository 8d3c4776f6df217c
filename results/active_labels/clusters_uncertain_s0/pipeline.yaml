status: complete
rounds: 1
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/clusters_uncertain_s0/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: [2, 6, 9, 14, 17, 19, 23, 26, 27]
seed: 0
git_commit: 186738ce7b0267db25bd906c8ce24e9ad7cdbb7b-dirty
updated: 2026-12-24T21:20:38Z
seconds_this_run: 259.364306057
phases:
  - phase: teacher
    dir: /work/al/runs/clusters_uncertain_s0/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/clusters_uncertain_s0/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 112.65950995599991
    tr_scores:
      1: 0.20366666666666666
      10: 0.09816666666666599
      50: 0.06940000000000077
      100: 0.05939000000000061
      200: 0.051436666666666714
    validation_tr1: 0.08461538461538462
  - phase: relabel_round_1
    dir: /work/al/runs/clusters_uncertain_s0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.344406053
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/clusters_uncertain_s0/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/clusters_uncertain_s0/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 141.40501256399983
    tr_scores:
      1: 0.9686666666666667
      10: 0.961233333333335
      50: 0.9416800000000073
      100: 0.8482566666666649
      200: 0.4666666666666601
    validation_tr1: 0.9692307692307692
selected:
  phase: student_1
  checkpoint: /work/al/runs/clusters_uncertain_s0/pipeline/student_1/ckpt_003000
  by: last phase
  validation_tr1: 0.9692307692307692
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: 2288bec712b725c8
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
