status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it2b/pointmass/labels/0e6dac772f18_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: 6b9b2060cd133500c1703ae0e1b0b3f91b69d23c
updated: 2026-12-22T13:12:29Z
seconds_this_run: 2217.702304688
phases:
  - phase: teacher
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k10_seed2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 518.9090972949998
    tr_scores:
      1: 0.97175
      10: 0.9653749999999949
      50: 0.9581099999999847
      100: 0.953759999999976
      200: 0.9477674999999806
    validation_tr1: 0.9722222222222222
  - phase: relabel_round_1
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.061324003
    tr_scores:
      200: 0.9766476034858388
  - phase: student_1
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 701.5549777220011
    tr_scores:
      1: 0.97725
      10: 0.9733749999999912
      50: 0.9691824999999722
      100: 0.9661049999999695
      200: 0.9629568749999717
    validation_tr1: 0.9833333333333333
  - phase: relabel_round_2
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.189737866
    tr_scores:
      200: 0.9782761437908497
  - phase: student_2
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 693.8050398529975
    tr_scores:
      1: 0.982125
      10: 0.9784874999999945
      50: 0.9735324999999784
      100: 0.9708099999999753
      200: 0.967658124999976
    validation_tr1: 0.9847222222222223
  - phase: relabel_round_3
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 1.80022876
    tr_scores:
      200: 0.9792474582425563
  - phase: student_3
    dir: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 799.2248761090005
    tr_scores:
      1: 0.98425
      10: 0.9802124999999943
      50: 0.976377499999976
      100: 0.9751187499999706
      200: 0.9735899999999689
    validation_tr1: 0.9833333333333333
selected:
  phase: student_2
  checkpoint: /work/main/data/repro_it2b/pointmass/cpu_f15_aug_k200_seed2/pipeline/student_2/ckpt_008000
  validation_tr1: 0.9847222222222223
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
  labels_hash: 5b9a3d12e785eb16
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
