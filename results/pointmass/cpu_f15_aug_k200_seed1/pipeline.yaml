status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it1/pointmass/labels/0e6dac772f18_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: ac323b10012b26b2e979660fc4dd5c820195636e
updated: 2026-12-22T11:44:59Z
seconds_this_run: 2146.589559047
phases:
  - phase: teacher
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/teacher/ckpt_008000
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
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.052577879
    tr_scores:
      200: 0.965183369644154
  - phase: student_1
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 689.0379010239976
    tr_scores:
      1: 0.954125
      10: 0.9422499999999914
      50: 0.9273374999999723
      100: 0.9195412499999656
      200: 0.9108524999999602
    validation_tr1: 0.9763888888888889
  - phase: relabel_round_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.288362543
    tr_scores:
      200: 0.9706908133623819
  - phase: student_2
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 721.9892141270014
    tr_scores:
      1: 0.9615
      10: 0.9506124999999925
      50: 0.9387649999999754
      100: 0.9313674999999637
      200: 0.9226137499999666
    validation_tr1: 0.9805555555555555
  - phase: relabel_round_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.243678689
    tr_scores:
      200: 0.9737808641975308
  - phase: student_3
    dir: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 712.0347405849997
    tr_scores:
      1: 0.972875
      10: 0.9607999999999927
      50: 0.9466974999999739
      100: 0.9396762499999634
      200: 0.9322956249999649
    validation_tr1: 0.9763888888888889
selected:
  phase: student_2
  checkpoint: /work/main/data/repro_it1/pointmass/cpu_f15_aug_k200_seed1/pipeline/student_2/ckpt_008000
  validation_tr1: 0.9805555555555555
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
