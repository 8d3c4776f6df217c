status: complete
rounds: 0
dataset_dir: /work/main/data/repro/pointmass/demos_800pt_seed0
dataset_fingerprint: 368751acdbe76340
labels_file: /work/folds10b/pointmass/labels/58eb93128d47_f100_fold6_seed1.yaml
labelled_fraction: 1
seed: 1
git_commit: 0a27680a763e4d5907adb4972f35e53c89152ca5
updated: 2026-12-24T07:53:13Z
seconds_this_run: 348.689682176
phases:
  - phase: teacher
    dir: /work/folds10b/pointmass/cpu_f100_contrastive_fold6_seed1/pipeline/teacher
    complete: true
    checkpoint: /work/folds10b/pointmass/cpu_f100_contrastive_fold6_seed1/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 340.1598648909999
    tr_scores:
      1: 0.94625
      10: 0.9355374999999974
      50: 0.9267374999999959
      100: 0.9234437499999957
      200: 0.9190181249999951
    validation_tr1: 0.9486111111111111
selected:
  phase: teacher
  checkpoint: /work/folds10b/pointmass/cpu_f100_contrastive_fold6_seed1/pipeline/teacher/ckpt_008000
  validation_tr1: 0.9486111111111111
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
  labels_hash: a7ecc458a47fce41
  config:
    env: pointmass
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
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
      warmup_steps: 200
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
