status: complete
rounds: 1
dataset_dir: /work/rp3/reacher/demos_400pt_seed0
dataset_fingerprint: 96b9d69f46cd10d5
labels_file: /work/rp3s1/reacher/labels/d58853919bcb_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 5513b3b77055621a3da5e5331a83ad1d418151f1
updated: 2026-12-24T17:06:28Z
seconds_this_run: 2137.764796747
phases:
  - phase: teacher
    dir: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1077.6479357899966
    tr_scores:
      1: 0.8972916666666667
      10: 0.8871458333333431
      50: 0.876445833333344
      100: 0.8701708333333353
      200: 0.8607864583333292
    validation_tr1: 0.9925
  - phase: relabel_round_1
    dir: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.394049347
    tr_scores:
      10: 0.9910130718954249
  - phase: student_1
    dir: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/student_1
    complete: true
    checkpoint: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1046.0712089450014
    tr_scores:
      1: 0.945
      10: 0.931166666666668
      50: 0.9240500000000018
      100: 0.9188145833333201
      200: 0.9092406249999933
    validation_tr1: 0.9925
selected:
  phase: student_1
  checkpoint: /work/rp3s1/reacher/cpu_f15_aug_k10_seed1/pipeline/student_1/ckpt_008000
  validation_tr1: 0.9925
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
  dataset_fingerprint: 96b9d69f46cd10d5
  labels_hash: 6c32728fd15d80b3
  config:
    env: reacher
    phase: teacher
    seed: 1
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
      shared_frame_encoder: false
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
