status: complete
rounds: 1
dataset_dir: /tmp/mj_fresh/pinpad/demos
dataset_fingerprint: c5933088102b4df9
labels_file: /tmp/mj_fresh/pinpad/labels.yaml
labelled_fraction: 0.15
seed: 0
git_commit: b81ed23d9e400027295f1cc784b9bcad17fd5fde
updated: 2026-12-24T03:33:40Z
seconds_this_run: 172.48993725
phases:
  - phase: teacher
    dir: /tmp/mj_fresh/pinpad/pipeline/teacher
    complete: true
    checkpoint: /tmp/mj_fresh/pinpad/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 70.50498124800013
    tr_scores:
      1: 0.7233333333333334
      10: 0.6564166666666641
      50: 0.38000000000000056
      100: 0.23845000000000052
      200: 0.14480416666666718
    validation_tr1: 0.5431034482758621
  - phase: relabel_round_1
    dir: /tmp/mj_fresh/pinpad/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.120148689
    tr_scores:
      10: 1
  - phase: student_1
    dir: /tmp/mj_fresh/pinpad/pipeline/student_1
    complete: true
    checkpoint: /tmp/mj_fresh/pinpad/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 98.23675280300003
    tr_scores:
      1: 0.9741666666666666
      10: 0.9609999999999996
      50: 0.7057333333333287
      100: 0.37034999999999535
      200: 0.18975416666666362
    validation_tr1: 0.9224137931034483
selected:
  phase: student_1
  checkpoint: /tmp/mj_fresh/pinpad/pipeline/student_1/ckpt_003000
  validation_tr1: 0.9224137931034483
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
  dataset_fingerprint: c5933088102b4df9
  labels_hash: 4315b1277ddc381b
  config:
    env: pinpad
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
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
