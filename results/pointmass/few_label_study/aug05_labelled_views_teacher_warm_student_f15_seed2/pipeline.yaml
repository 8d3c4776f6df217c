status: complete
rounds: 1
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: 9e196c731fccc6c7e7879919813060c98c4cb47b
updated: 2026-12-18T09:22:19Z
seconds_this_run: 1444.379067749
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s2/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_w05_auglab_s2/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1275.6169454930014
    tr_scores:
      1: 0.915875
      10: 0.9016249999999957
      50: 0.889544999999979
      100: 0.8842787499999648
      200: 0.8801843749999617
    validation_tr1: 0.9625
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s2/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 4.26531467
    tr_scores:
      10: 0.9694807552650689
  - phase: student_1
    dir: /work/main/data/exp/pm15_auglab_warm_plain_s2/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s2/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1432.3619447160047
    tr_scores:
      1: 0.93025
      10: 0.9214624999999936
      50: 0.9104174999999757
      100: 0.9063324999999597
      200: 0.9024043749999598
    validation_tr1: 0.9722222222222222
selected:
  phase: student_1
  checkpoint: /work/main/data/exp/pm15_auglab_warm_plain_s2/student_1/ckpt_008000
  validation_tr1: 0.9722222222222222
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
  dataset_fingerprint: a9ad4a38e0fb0313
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
      weight_decay: 0
