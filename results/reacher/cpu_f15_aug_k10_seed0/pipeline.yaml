status: complete
rounds: 1
dataset_dir: /work/reacherproto2/reacher/demos_400pt_seed0
dataset_fingerprint: 91de05c854d0a643
labels_file: /work/reacherproto2/reacher/labels/79cb48ca87a4_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: dab7175e398768eb1c2f30797b40e41e171c0872
updated: 2026-12-24T15:14:36Z
seconds_this_run: 1156.730770041
phases:
  - phase: teacher
    dir: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 495.870430738001
    tr_scores:
      1: 0.9191666666666667
      10: 0.897812500000008
      50: 0.879125000000011
      100: 0.869122916666664
      200: 0.8576906249999943
    validation_tr1: 0.9925
  - phase: relabel_round_1
    dir: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.825693759
    tr_scores:
      10: 0.9932679738562091
  - phase: student_1
    dir: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 652.1869090440007
    tr_scores:
      1: 0.94375
      10: 0.9211041666666697
      50: 0.9016416666666709
      100: 0.8921937499999982
      200: 0.8805437499999911
    validation_tr1: 1
selected:
  phase: student_1
  checkpoint: /work/reacherproto2/reacher/cpu_f15_aug_k10_seed0/pipeline/student_1/ckpt_008000
  validation_tr1: 1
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
  dataset_fingerprint: 91de05c854d0a643
  labels_hash: 1d88313c0a69d3a8
  config:
    env: reacher
    phase: teacher
    seed: 0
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
