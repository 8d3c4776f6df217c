status: complete
rounds: 1
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/pinpad_stratified_s1/labels.yaml
labelled_fraction: 0.0222
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: []
seed: 1
git_commit: f485d35a4404f8f4c0c1befaa3006be5e924c40e-dirty
updated: 2026-12-24T21:39:24Z
seconds_this_run: 229.071417106
phases:
  - phase: teacher
    dir: /work/al/runs/pinpad_stratified_s1/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/pinpad_stratified_s1/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 90.2577796129997
    tr_scores:
      1: 0.207
      10: 0.09359999999999895
      50: 0.06576666666666747
      100: 0.05790666666666729
      200: 0.05050833333333351
    validation_tr1: 0.09230769230769231
  - phase: relabel_round_1
    dir: /work/al/runs/pinpad_stratified_s1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.316798291
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/pinpad_stratified_s1/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/pinpad_stratified_s1/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 134.07740045499997
    tr_scores:
      1: 0.9743333333333334
      10: 0.9601333333333352
      50: 0.913406666666672
      100: 0.7617966666666779
      200: 0.43250999999999895
    validation_tr1: 0.9576923076923077
selected:
  phase: student_1
  checkpoint: /work/al/runs/pinpad_stratified_s1/pipeline/student_1/ckpt_003000
  by: last phase
  validation_tr1: 0.9576923076923077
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
  labels_hash: a0bd21a0fbbb5a55
  config:
    env: pinpad
    phase: teacher
    seed: 1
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
