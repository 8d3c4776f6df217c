status: complete
rounds: 0
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/repro_pmF0/pointmass/labels/6c3a39193f27_f100_seed0.yaml
labelled_fraction: 1
seed: 0
git_commit: 12078a91d70cb1477e3fa69eef30789be32d10ea
updated: 2026-12-18T06:20:34Z
seconds_this_run: 2493.908493746
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm100_16k_s0/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm100_16k_s0/teacher/ckpt_016000
    step: 16000
    compute_seconds: 2485.745307650014
    tr_scores:
      1: 0.9865
      10: 0.9810749999999996
      50: 0.974434999999999
      100: 0.9689012499999884
      200: 0.9609324999999959
    validation_tr1: 0.9805555555555555
selected:
  phase: teacher
  checkpoint: /work/main/data/exp/pm100_16k_s0/teacher/ckpt_016000
  validation_tr1: 0.9805555555555555
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 16000
  student_steps: 8000
  dataset_fingerprint: a9ad4a38e0fb0313
  labels_hash: 06452f38247c4829
  config:
    env: pointmass
    phase: teacher
    seed: 0
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 16000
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
      self_supervised_weight: 0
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
