status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it1/pointmass/labels/0e6dac772f18_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 466177e3f84777968052d8b81779e987680273be
updated: 2026-12-22T09:18:35Z
seconds_this_run: 2068.257876998
phases:
  - phase: teacher
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 516.5532849880008
    tr_scores:
      1: 0.93375
      10: 0.9268749999999942
      50: 0.914339999999978
      100: 0.9053987499999776
      200: 0.8948831249999741
    validation_tr1: 0.9722222222222222
  - phase: relabel_round_1
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.124627808
    tr_scores:
      50: 0.967483660130719
  - phase: student_1
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 695.167226111999
    tr_scores:
      1: 0.951
      10: 0.9398374999999927
      50: 0.9259099999999714
      100: 0.9178174999999617
      200: 0.9093087499999605
    validation_tr1: 0.9777777777777777
  - phase: relabel_round_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 1.963487662
    tr_scores:
      50: 0.9719099491648511
  - phase: student_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 661.9595292480019
    tr_scores:
      1: 0.960875
      10: 0.951649999999991
      50: 0.9399824999999712
      100: 0.9326924999999657
      200: 0.9247281249999684
    validation_tr1: 0.975
  - phase: relabel_round_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.055176502
    tr_scores:
      50: 0.9727487291212782
  - phase: student_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 689.1253572759983
    tr_scores:
      1: 0.96925
      10: 0.9613499999999904
      50: 0.9504149999999701
      100: 0.9443737499999649
      200: 0.938014374999967
    validation_tr1: 0.9791666666666666
selected:
  phase: student_3
  checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k50_seed1/pipeline/student_3/ckpt_008000
  validation_tr1: 0.9791666666666666
settings:
  k: 50
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  student_overrides: [loss.self_supervised_weight=0.05, loss.augment_labelled=false]
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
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
