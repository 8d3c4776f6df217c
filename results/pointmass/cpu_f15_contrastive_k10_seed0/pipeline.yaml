status: complete
rounds: 1
dataset_dir: /tmp/ssosil_collection_bench
dataset_fingerprint: c2d0cea0c0d04d97
labels_file: /work/main/data/repro_pm15/pointmass/labels/56320444e6c0_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: 2f73a85f08c6d15e99505bac7a1a2215b9b7e2ed
updated: 2026-12-14T00:42:50Z
seconds_this_run: 2464.641341401
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/teacher/ckpt_004000
    step: 4000
    compute_seconds: 1413.2468736919993
    tr_scores:
      1: 0.39225
      10: 0.37979999999999525
      50: 0.3712274999999975
      100: 0.3674637500000034
      200: 0.35164875000000106
  - phase: relabel_round_1
    dir: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.574500541
    tr_scores:
      10: 0.3304103122730574
  - phase: student_1
    dir: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pm15/pointmass/cpu_f15_contrastive_k10_seed0/pipeline/student_1/ckpt_004000
    step: 4000
    compute_seconds: 992.5137382530027
    tr_scores:
      1: 0.41125
      10: 0.3977124999999966
      50: 0.3837350000000015
      100: 0.3762412500000026
      200: 0.3546131250000004
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 4000
  student_steps: 4000
  dataset_fingerprint: c2d0cea0c0d04d97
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
    steps: 4000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    plot_script: ""
    model:
      frame_stack: 2
      image_size: 32
      conv_channels: [32, 64, 64, 128, 128]
      conv_strides: [2, 1, 2, 1, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: true
      group_norm: false
      coord_conv: false
      input_scale: 4
      film_zero_init: true
      demo_encoder: final_frame
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 0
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
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
