status: complete
rounds: 2
dataset_dir: /work/dm/pp/demos
dataset_fingerprint: 32f48e5901dea707
labels_file: /work/al/runs/clusters_farthest_lc52_s2/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 52
  validation: 0
  validation_read_by: none
  total: 52
  training_demos: 2600
  fraction: 0.02
  unpaired_tasks: [1, 2, 4, 6, 7, 9, 12, 16, 17, 19, 20, 26]
seed: 2
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
updated: 2026-12-25T02:30:19Z
seconds_this_run: 821.920919771
phases:
  - phase: teacher
    dir: /work/al/runs/clusters_farthest_lc52_s2/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s2/pipeline/teacher/ckpt_003000
    step: 3000
    compute_seconds: 234.9733711469999
    tr_scores:
      1: 0.209
      10: 0.0932999999999995
      50: 0.06682000000000059
      100: 0.05838000000000038
      200: 0.051200000000000405
    validation_tr1: 0.06923076923076923
  - phase: relabel_round_1
    dir: /work/al/runs/clusters_farthest_lc52_s2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.43311906
    tr_scores:
      10: 1
  - phase: student_1
    dir: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_1/ckpt_003000
    step: 3000
    compute_seconds: 355.41563385799924
    tr_scores:
      1: 0.9823333333333333
      10: 0.9724000000000013
      50: 0.9479533333333402
      100: 0.8391133333333296
      200: 0.4636116666666631
    validation_tr1: 0.9461538461538461
  - phase: relabel_round_2
    dir: /work/al/runs/clusters_farthest_lc52_s2/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 0.638113789
    tr_scores:
      10: 1
  - phase: student_2
    dir: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_2
    complete: true
    checkpoint: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_2/ckpt_003000
    step: 3000
    compute_seconds: 210.6374436939996
    tr_scores:
      1: 0.9853333333333333
      10: 0.9800666666666664
      50: 0.9788333333333334
      100: 0.9494333333333288
      200: 0.4812733333333245
    validation_tr1: 0.9807692307692307
selected:
  phase: student_2
  checkpoint: /work/al/runs/clusters_farthest_lc52_s2/pipeline/student_2/ckpt_003000
  by: last phase
  validation_tr1: 0.9807692307692307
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
  labels_hash: e85148668c13aa0f
  config:
    env: pinpad
    phase: teacher
    seed: 2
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
