status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_pm30_2/pointmass/labels/2ba483694c10_f30_seed2.yaml
labelled_fraction: 0.3
seed: 2
git_commit: 637d3cf9e5a9423fa2f05970897757bc04fdae18
updated: 2026-12-22T01:56:16Z
seconds_this_run: 3516.246477528
phases:
  - phase: teacher
    dir: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1773.6443050739952
    tr_scores:
      1: 0.96775
      10: 0.9585499999999965
      50: 0.9483599999999802
      100: 0.9417799999999716
      200: 0.9329006249999683
    validation_tr1: 0.9736111111111111
  - phase: relabel_round_1
    dir: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 6.55286355
    tr_scores:
      10: 0.976873897707231
  - phase: student_1
    dir: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1701.6109021870004
    tr_scores:
      1: 0.990375
      10: 0.9891499999999985
      50: 0.98730749999999
      100: 0.9862049999999825
      200: 0.9846006249999795
    validation_tr1: 0.9902777777777778
selected:
  phase: student_1
  checkpoint: /work/main/data/repro_pm30_2/pointmass/cpu_f30_aug_k10_seed2/pipeline/student_1/ckpt_008000
  validation_tr1: 0.9902777777777778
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
  labels_hash: 07a22fbbf115c5a0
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
