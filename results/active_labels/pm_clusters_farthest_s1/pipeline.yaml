status: complete
rounds: 1
dataset_dir: /work/dm/pm/demos
dataset_fingerprint: 368751acdbe76340
labels_file: /work/al/runs/pm_clusters_farthest_s1/round_2/labels.yaml
labelled_fraction: 0.02
labels_used:
  labelled: 144
  validation: 0
  validation_read_by: none
  total: 144
  training_demos: 7200
  fraction: 0.02
  unpaired_tasks: []
seed: 1
git_commit: cbe1ac77ac8f20001b60eb36a06a4373f8dcd699
updated: 2026-12-24T23:31:49Z
seconds_this_run: 1293.429603857
phases:
  - phase: teacher
    dir: /work/al/runs/pm_clusters_farthest_s1/pipeline/teacher
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s1/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 620.4353859099983
    tr_scores:
      1: 0.8865
      10: 0.8602999999999894
      50: 0.8296299999999719
      100: 0.8139937499999723
      200: 0.797802499999987
    validation_tr1: 0.9111111111111111
  - phase: relabel_round_1
    dir: /work/al/runs/pm_clusters_farthest_s1/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 3.507136269
    tr_scores:
      10: 0.9110795454545455
  - phase: student_1
    dir: /work/al/runs/pm_clusters_farthest_s1/pipeline/student_1
    complete: true
    checkpoint: /work/al/runs/pm_clusters_farthest_s1/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 656.6397375349993
    tr_scores:
      1: 0.892875
      10: 0.8689999999999859
      50: 0.844894999999965
      100: 0.8314437499999715
      200: 0.8168949999999919
    validation_tr1: 0.9416666666666667
selected:
  phase: student_1
  checkpoint: /work/al/runs/pm_clusters_farthest_s1/pipeline/student_1/ckpt_008000
  by: last phase
  validation_tr1: 0.9416666666666667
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
  labels_hash: 45679c5815b8d4f9
  config:
    env: pointmass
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
