status: complete
rounds: 1
dataset_dir: /work/dm/pm/demos
dataset_fingerprint: 368751acdbe76340
labels_file: /work/al/runs/pm_clusters_farthest_s2/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 144
  validation: 0
  validation_read_by: none
  total: 144
  training_demos: 7200
  fraction: 0.02
  unpaired_tasks: []
seed: 2
git_commit: 159aedda943150c3dc7e3621abf59810b60fe75c
updated: 2026-12-25T03:11:13Z
seconds_this_run: 1772.132299039
phases:
  - phase: teacher
    dir: /work/al/runs/pm_clusters_farthest_s2/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 830.9542760440008
    tr_scores:
      1: 0.908375
      10: 0.8831624999999893
      50: 0.8576799999999818
      100: 0.8452099999999806
      200: 0.8307068749999852
    validation_tr1: 0.9541666666666667
  - phase: relabel_round_1
    dir: /work/al/runs/pm_clusters_farthest_s2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 3.114756106
    tr_scores:
      10: 0.9307449494949495
  - phase: student_1
    dir: /work/al/runs/pm_clusters_farthest_s2/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s2/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 921.1793507930055
    tr_scores:
      1: 0.941
      10: 0.9209999999999884
      50: 0.9010749999999704
      100: 0.8899324999999596
      200: 0.8767737499999635
    validation_tr1: 0.9638888888888889
selected:
  phase: student_1
  checkpoint: /work/al/runs/pm_clusters_farthest_s2/pipeline/student_1/ckpt_008000
  by: last phase
  validation_tr1: 0.9638888888888889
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
  dataset_fingerprint: 368751acdbe76340
  labels_hash: 7f16b480e310316b
  config:
    env: pointmass
    phase: teacher
    seed: 2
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
