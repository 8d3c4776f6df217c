status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 9ba608f1d94189dc
labels_file: /work/main/data/repro_pmE/pointmass/labels/144b72366a5c_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 7ad2b31c87287c377ba05f72f1889eb0a616225f-dirty
updated: 2026-12-17T09:03:06Z
seconds_this_run: 3917.080737129
phases:
  - phase: teacher
    dir: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 2191.116414607997
    tr_scores:
      1: 0.557
      10: 0.5255500000000016
      50: 0.5039150000000121
      100: 0.4926025000000031
      200: 0.4760543750000007
  - phase: relabel_round_1
    dir: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.069436243
    tr_scores:
      10: 0.5134531590413943
  - phase: student_1
    dir: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pmE/pointmass/cpu_f15_aug_k10_seed1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1698.1286610949994
    tr_scores:
      1: 0.6165
      10: 0.5859750000000027
      50: 0.5649200000000106
      100: 0.552673750000003
      200: 0.532893124999999
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 9ba608f1d94189dc
  labels_hash: fee14827a763bfa9
  config:
    env: pointmass
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 8000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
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
      imitation: true
      contrastive_weight: 1
      temperature: 0.1
      self_supervised_weight: 0.05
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
