status: complete
rounds: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/clusters_farthest_lc52_s1/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: [6, 7, 10, 13, 15, 16, 17, 19, 20, 21, 22, 26, 28]
seed: 1
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
updated: 2026-12-25T02:13:23Z
seconds_this_run: 548.788234536
phases:
  - phase: teacher
    dir: /work/al/runs/clusters_farthest_lc52_s1/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s1/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 145.47308000099994
    tr_scores:
      1: 0.21766666666666667
      10: 0.1013333333333326
      50: 0.06690666666666742
      100: 0.058380000000000355
      200: 0.05123000000000009
    validation_tr1: 0.13076923076923078
  - phase: relabel_round_1
    dir: /work/al/runs/clusters_farthest_lc52_s1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 0.419410718
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 236.81269089999927
    tr_scores:
      1: 0.9643333333333334
      10: 0.9511666666666702
      50: 0.9018066666666736
      100: 0.7541633333333392
      200: 0.44948499999999564
    validation_tr1: 0.9692307692307692
  - phase: relabel_round_2
    dir: /work/al/runs/clusters_farthest_lc52_s1/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 0.455607295
    tr_scores:
      10: 1
  - phase: student_2
    dir: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_2
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_2/ckpt_003000
    step: 3000
    compute_seconds: 155.79902310399999
    tr_scores:
      1: 0.9816666666666667
      10: 0.9747000000000002
      50: 0.9337666666666652
      100: 0.7965166666666698
      200: 0.4242883333333277
    validation_tr1: 0.9769230769230769
selected:
  phase: student_2
  checkpoint: /work/al/runs/clusters_farthest_lc52_s1/pipeline/student_2/ckpt_003000
  by: last phase
  validation_tr1: 0.9769230769230769
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  selection: self
  min_confidence: 0
  label_clusters: 52
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: 32f48e5901dea707
  labels_hash: 95f7fae676ee17ef
  config:
    env: pinpad
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
    precision: fp32
    dataset_dir: ""
    labels_file: ""
    robot_file: ""
    run_dir: ""
    steps: 3000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
    init_checkpoint: ""
    plot_script: ""
    model:
      frame_stack: 1
      image_size: 16
      conv_channels: [32, 32, 32, 32, 32]
      conv_strides: [2, 1, 1, 1, 1]
      feature_dim: 128
      embedding_dim: 64
      hidden: 128
      film_blocks: 3
      conv_film: false
      shared_frame_encoder: true
      input_scale: 1
      film_zero_init: false
      conditioning: demo
      demo_encoder: compositional
      transformer_layers: 2
      transformer_heads: 2
      d_model: 64
      max_demo_frames: 1
      status_rows: 2
    loss:
      contrastive_weight: 1
      temperature: 0.1
      self_supervised_weight: 0
      pseudo_pair_weight: 0.5
      augment_labelled: false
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
      warmup_steps: 100
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
