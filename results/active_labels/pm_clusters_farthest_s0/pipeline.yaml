status: complete
rounds: 1
dataset_dir: /work/dm/pm/demos
dataset_fingerprint: 368751acdbe76340
labels_file: /work/al/runs/pm_clusters_farthest_s0/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 144
  validation: 0
  validation_read_by: none
  total: 144
  training_demos: 7200
  fraction: 0.02
  unpaired_tasks: []
seed: 0
git_commit: bd8dbd7123a51273f35a0778954d8ce462adb644-dirty
updated: 2026-12-24T22:59:47Z
seconds_this_run: 1224.565987698
phases:
  - phase: teacher
    dir: /work/al/runs/pm_clusters_farthest_s0/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 540.0312267850004
    tr_scores:
      1: 0.883875
      10: 0.853274999999991
      50: 0.8182974999999842
      100: 0.800958749999986
      200: 0.7809593749999918
    validation_tr1: 0.8833333333333333
  - phase: relabel_round_1
    dir: /work/al/runs/pm_clusters_farthest_s0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 2.189225211
    tr_scores:
      10: 0.9078756313131313
  - phase: student_1
    dir: /work/al/runs/pm_clusters_farthest_s0/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 670.5449859799984
    tr_scores:
      1: 0.8935
      10: 0.8727499999999844
      50: 0.8447324999999791
      100: 0.8293374999999799
      200: 0.810993749999981
    validation_tr1: 0.9111111111111111
selected:
  phase: student_1
  checkpoint: /work/al/runs/pm_clusters_farthest_s0/pipeline/student_1/ckpt_008000
  by: last phase
  validation_tr1: 0.9111111111111111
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
  dataset_fingerprint: 368751acdbe76340
  labels_hash: d7a48a2bfeee1a8c
  config:
    env: pointmass
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    precision: fp32
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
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
      weight_decay: 1e-04
