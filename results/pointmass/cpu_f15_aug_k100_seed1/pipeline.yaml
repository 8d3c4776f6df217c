status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it1/pointmass/labels/0e6dac772f18_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 96b380409e3ba9e1f59b920628b7918b0023cdd6
updated: 2026-12-22T09:57:06Z
seconds_this_run: 2115.412230943
phases:
  - phase: teacher
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/teacher/ckpt_008000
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
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 4.959342048
    tr_scores:
      100: 0.9661092955700799
  - phase: student_1
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 682.9888444669956
    tr_scores:
      1: 0.951875
      10: 0.939712499999994
      50: 0.9242549999999723
      100: 0.9163162499999644
      200: 0.9077987499999621
    validation_tr1: 0.9819444444444444
  - phase: relabel_round_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.153257238
    tr_scores:
      100: 0.9698674655047204
  - phase: student_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 717.0236800449998
    tr_scores:
      1: 0.96225
      10: 0.9515624999999924
      50: 0.9394299999999711
      100: 0.9321637499999651
      200: 0.9239868749999631
    validation_tr1: 0.9722222222222222
  - phase: relabel_round_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.07641801
    tr_scores:
      100: 0.9727832244008715
  - phase: student_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 692.6865438559965
    tr_scores:
      1: 0.9675
      10: 0.9566499999999911
      50: 0.9437674999999696
      100: 0.9365499999999577
      200: 0.9291862499999607
    validation_tr1: 0.9805555555555555
selected:
  phase: student_1
  checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k100_seed1/pipeline/student_1/ckpt_008000
  validation_tr1: 0.9819444444444444
settings:
  k: 100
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
