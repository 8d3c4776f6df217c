status: complete
rounds: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: b3f1b6c34488e5523ed47d2b260facb55f678e67
updated: 2026-12-18T10:04:24Z
seconds_this_run: 1271.959083095
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_w05_auglabwd_s2/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_w05_auglabwd_s2/teacher/ckpt_008000
    step: 8000
    compute_seconds: 1262.8200816209978
    tr_scores:
      1: 0.946375
      10: 0.9390999999999988
      50: 0.9297774999999896
      100: 0.9245362499999751
      200: 0.9171424999999745
    validation_tr1: 0.9888888888888889
selected:
  phase: teacher
  checkpoint: /work/main/data/exp/pm15_w05_auglabwd_s2/teacher/ckpt_008000
  validation_tr1: 0.9888888888888889
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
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
      weight_decay: 1e-04
