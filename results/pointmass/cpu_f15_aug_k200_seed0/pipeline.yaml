status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
updated: 2026-12-22T11:04:51Z
seconds_this_run: 2031.094016203
phases:
  - phase: teacher
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 502.6202832100026
    tr_scores:
      1: 0.952
      10: 0.9366249999999974
      50: 0.9233024999999885
      100: 0.9160674999999842
      200: 0.9072349999999824
    validation_tr1: 0.9791666666666666
  - phase: relabel_round_1
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.213469007
    tr_scores:
      200: 0.9709295570079883
  - phase: student_1
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 665.9105055950012
    tr_scores:
      1: 0.984125
      10: 0.9828499999999973
      50: 0.9799024999999891
      100: 0.9781249999999811
      200: 0.975603124999982
    validation_tr1: 0.9791666666666666
  - phase: relabel_round_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 1.806631555
    tr_scores:
      200: 0.9875308641975309
  - phase: student_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 670.3791481099996
    tr_scores:
      1: 0.986875
      10: 0.9853624999999975
      50: 0.983359999999989
      100: 0.9819087499999848
      200: 0.9800268749999823
    validation_tr1: 0.9861111111111112
  - phase: relabel_round_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 1.794957016
    tr_scores:
      200: 0.9879084967320262
  - phase: student_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 673.3332870649974
    tr_scores:
      1: 0.987375
      10: 0.9876874999999973
      50: 0.9859974999999902
      100: 0.9854612499999857
      200: 0.9843218749999836
    validation_tr1: 0.9875
selected:
  phase: student_3
  checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k200_seed0/pipeline/student_3/ckpt_008000
  validation_tr1: 0.9875
settings:
  k: 200
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  student_overrides: [loss.self_supervised_weight=0.05, loss.augment_labelled=false]
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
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
