status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_pm5_2/pointmass/labels/0e6dac772f18_f5_seed2.yaml
labelled_fraction: 0.05
seed: 2
git_commit: b322812c3b8c68ac919bc36b285479dcedde75b4
updated: 2026-12-22T13:09:17Z
seconds_this_run: 1278.260469121
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 543.5481633030015
    tr_scores:
      1: 0.916
      10: 0.902199999999996
      50: 0.8871824999999811
      100: 0.8790649999999703
      200: 0.8702581249999647
    validation_tr1: 0.9625
  - phase: relabel_round_1
    dir: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 2.113380269
    tr_scores:
      10: 0.9637426900584796
  - phase: student_1
    dir: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 720.517231112998
    tr_scores:
      1: 0.921875
      10: 0.9055374999999912
      50: 0.893214999999971
      100: 0.8868824999999622
      200: 0.8806468749999614
    validation_tr1: 0.9638888888888889
selected:
  phase: student_1
  checkpoint: /work/main/data/repro_pm5_2/pointmass/cpu_f5_aug_k10_seed2/pipeline/student_1/ckpt_008000
  validation_tr1: 0.9638888888888889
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
  labels_hash: 395dda8d0f57f7cc
  config:
    env: pointmass
    phase: teacher
    seed: 2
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
