status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: a9ad4a38e0fb0313
labels_file: /work/main/data/exp/labels/pm800_f15_seed1.yaml
labelled_fraction: 0.15
seed: 1
git_commit: 763193260893d6584b45f5055aee1be801fbb50e
updated: 2026-12-18T06:12:44Z
seconds_this_run: 3039.774363426
phases:
  - phase: teacher
    dir: /work/main/data/exp/pm15_t05s005warm_s1/teacher
    complete: true
    checkpoint: /work/main/data/exp/pm15_aug05self_s1/teacher/ckpt_008000
    step: 8000
    compute_seconds: 2462.010286383001
    tr_scores:
      1: 0.75525
      10: 0.7204249999999962
      50: 0.6942949999999956
      100: 0.6803512499999981
      200: 0.6636837499999971
    validation_tr1: 0.7361111111111112
  - phase: relabel_round_1
    dir: /work/main/data/exp/pm15_t05s005warm_s1/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 14.292584737
    tr_scores:
      10: 0.726924473493101
  - phase: student_1
    dir: /work/main/data/exp/pm15_t05s005warm_s1/student_1
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_1/ckpt_008000
    step: 8000
    compute_seconds: 1364.6249217410068
    tr_scores:
      1: 0.7975
      10: 0.7713999999999944
      50: 0.7495574999999928
      100: 0.7388512499999884
      200: 0.7278975000000004
    validation_tr1: 0.7652777777777777
  - phase: relabel_round_2
    dir: /work/main/data/exp/pm15_t05s005warm_s1/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.638539364
    tr_scores:
      10: 0.7852759622367466
  - phase: student_2
    dir: /work/main/data/exp/pm15_t05s005warm_s1/student_2
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_2/ckpt_008000
    step: 8000
    compute_seconds: 1596.8461151689946
    tr_scores:
      1: 0.828625
      10: 0.8155374999999925
      50: 0.7956574999999764
      100: 0.7862374999999778
      200: 0.7740812499999934
    validation_tr1: 0.8333333333333334
  - phase: relabel_round_3
    dir: /work/main/data/exp/pm15_t05s005warm_s1/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 8.187366495
    tr_scores:
      10: 0.8270152505446623
  - phase: student_3
    dir: /work/main/data/exp/pm15_t05s005warm_s1/student_3
    complete: true
    checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_3/ckpt_008000
    step: 8000
    compute_seconds: 3010.7372757930143
    tr_scores:
      1: 0.869375
      10: 0.8440249999999917
      50: 0.8268049999999822
      100: 0.8158974999999716
      200: 0.802800624999983
    validation_tr1: 0.8736111111111111
selected:
  phase: student_3
  checkpoint: /work/main/data/exp/pm15_t05s005warm_s1/student_3/ckpt_008000
  validation_tr1: 0.8736111111111111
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
  labels_hash: fee14827a763bfa9
  config:
    env: pointmass
    phase: teacher
    seed: 1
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
