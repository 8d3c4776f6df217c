status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: bb9da307abf27e5af4ad5dfef2800a63956bd885
updated: 2026-12-18T06:08:59Z
seconds_this_run: 3368.920186001
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_t05s005warm_s2/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_aug05self_s2/teacher/ckpt_008000
    step: 8000
    compute_seconds: 2426.7429696460176
    tr_scores:
      1: 0.86825
      10: 0.85044999999999
      50: 0.8367349999999699
      100: 0.8295849999999688
      200: 0.8227437499999726
    validation_tr1: 0.9041666666666667
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm15_t05s005warm_s2/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 49.941238399
    tr_scores:
      10: 0.9012890341321714
  - phase: student_1
    dir: /work/main/data/exp/pm15_t05s005warm_s2/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s2/student_1/ckpt_008000
    step: 8000
    compute_seconds: 2489.265358052991
    tr_scores:
      1: 0.891
      10: 0.8772249999999869
      50: 0.8646999999999635
      100: 0.8588774999999619
      200: 0.8530006249999598
    validation_tr1: 0.9180555555555555
  - phase: relabel_round_2
    dir: /work/main/data/exp/pm15_t05s005warm_s2/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 3.042768999
    tr_scores:
      10: 0.9252541757443719
  - phase: student_2
    dir: /work/main/data/exp/pm15_t05s005warm_s2/student_2
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s2/student_2/ckpt_008000
    step: 8000
    compute_seconds: 2087.2048864289986
    tr_scores:
      1: 0.916875
      10: 0.8943624999999874
      50: 0.8811274999999675
      100: 0.874986249999969
      200: 0.8690462499999677
    validation_tr1: 0.9472222222222222
  - phase: relabel_round_3
    dir: /work/main/data/exp/pm15_t05s005warm_s2/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 28.535434818
    tr_scores:
      10: 0.9403413217138707
  - phase: student_3
    dir: /work/main/data/exp/pm15_t05s005warm_s2/student_3
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s2/student_3/ckpt_008000
    step: 8000
    compute_seconds: 3278.3815362079986
    tr_scores:
      1: 0.912375
      10: 0.8964624999999892
      50: 0.8852149999999652
      100: 0.87955624999996
      200: 0.8745093749999685
    validation_tr1: 0.9472222222222222
selected:
  phase: student_2
  checkpoint: /work/main/data/exp/pm15_t05s005warm_s2/student_2/ckpt_008000
  validation_tr1: 0.9472222222222222
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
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
      self_supervised_weight: 0.05
      pseudo_pair_weight: 0.5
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
