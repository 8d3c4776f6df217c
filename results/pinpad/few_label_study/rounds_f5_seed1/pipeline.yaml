status: complete
rounds: 4
dataset_dir: /work/main/data/pp100/demos
dataset_fingerprint: d60c6936aadc0163
labels_file: /work/main/data/exp/labels/pp100_f5_seed1.yaml
labelled_fraction: 0.05
seed: 1
git_commit: 8811966d235349c7cd643797a41bf900cabe6315-dirty
updated: 2026-12-17T14:31:30Z
seconds_this_run: 3314.740125402
phases:
  - phase: teacher
    dir: /work/main/data/exp/pp5_rounds_s1/teacher
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/teacher/ckpt_003000
    step: 3000
    compute_seconds: 931.8054459909981
    tr_scores:
      1: 0.7226666666666667
      10: 0.6386000000000018
      50: 0.529373333333334
      100: 0.4187566666666666
      200: 0.276756666666665
    validation_tr1: 0.6192307692307693
  - phase: relabel_round_1
    dir: /work/main/data/exp/pp5_rounds_s1/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.986625552
    tr_scores:
      10: 0.6400904977375566
  - phase: student_1
    dir: /work/main/data/exp/pp5_rounds_s1/student_1
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/student_1/ckpt_003000
    step: 3000
    compute_seconds: 695.782422889
    tr_scores:
      1: 0.829
      10: 0.760066666666671
      50: 0.6837133333333371
      100: 0.5625599999999912
      200: 0.36271333333333494
    validation_tr1: 0.8076923076923077
  - phase: relabel_round_2
    dir: /work/main/data/exp/pp5_rounds_s1/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 1.457623642
    tr_scores:
      10: 0.7613122171945701
  - phase: student_2
    dir: /work/main/data/exp/pp5_rounds_s1/student_2
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/student_2/ckpt_003000
    step: 3000
    compute_seconds: 443.95021302700025
    tr_scores:
      1: 0.891
      10: 0.845300000000003
      50: 0.7903133333333399
      100: 0.6664933333333365
      200: 0.40213000000000027
    validation_tr1: 0.8538461538461538
  - phase: relabel_round_3
    dir: /work/main/data/exp/pp5_rounds_s1/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 1.101763458
    tr_scores:
      10: 0.8453846153846154
  - phase: student_3
    dir: /work/main/data/exp/pp5_rounds_s1/student_3
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/student_3/ckpt_003000
    step: 3000
    compute_seconds: 484.1516793760002
    tr_scores:
      1: 0.9353333333333333
      10: 0.9063333333333347
      50: 0.8772000000000033
      100: 0.7623033333333396
      200: 0.42875166666666936
    validation_tr1: 0.8961538461538462
  - phase: relabel_round_4
    dir: /work/main/data/exp/pp5_rounds_s1/relabel_round_4
    complete: true
    step: 0
    compute_seconds: 1.156014391
    tr_scores:
      10: 0.9023529411764706
  - phase: student_4
    dir: /work/main/data/exp/pp5_rounds_s1/student_4
    complete: true
    checkpoint: /work/main/data/exp/pp5_rounds_s1/student_4/ckpt_003000
    step: 3000
    compute_seconds: 707.9090966900006
    tr_scores:
      1: 0.9306666666666666
      10: 0.9152666666666669
      50: 0.8913600000000028
      100: 0.7942066666666786
      200: 0.44103833333333303
    validation_tr1: 0.9192307692307692
stopped_by_rule: ""
settings:
  k: 10
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  teacher_steps: 3000
  student_steps: 3000
  dataset_fingerprint: d60c6936aadc0163
  labels_hash: a738b04e142ebe44
  config:
    env: pinpad
    phase: teacher
    seed: 1
    threads: 2
    device: cpu
    dataset_dir: ""
    labels_file: ""
    run_dir: ""
    steps: 3000
    checkpoint_every: 500
    keep_checkpoints: 0
    log_every_seconds: 5
    metrics_every: 10
    resume: true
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
      imitation: true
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
      warmup_steps: 100
      cosine_decay: true
      min_lr_ratio: 0
      grad_clip_norm: 1
      weight_decay: 0
