status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: c5d1e9b1d42a83fd29b4608f66aa1ae6ff234950
updated: 2026-12-22T09:13:14Z
seconds_this_run: 2156.519622994
phases:
  - phase: teacher
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 502.6202832100026
    tr_scores:
      1: 0.952
      10: 0.9366249999999974
      50: 0.9233024999999885
      100: 0.9160674999999842
      200: 0.9072349999999824
    validation_tr1: 0.9791666666666666
  - phase: relabel_round_1
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 5.119151927
    tr_scores:
      50: 0.9746187363834423
  - phase: student_1
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 736.0000723019962
    tr_scores:
      1: 0.98425
      10: 0.9836124999999966
      50: 0.9806849999999885
      100: 0.9792812499999832
      200: 0.9766374999999818
    validation_tr1: 0.9791666666666666
  - phase: relabel_round_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.63845983
    tr_scores:
      50: 0.9881045751633987
  - phase: student_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 700.4603378950003
    tr_scores:
      1: 0.9855
      10: 0.9857124999999965
      50: 0.9832724999999892
      100: 0.9821787499999849
      200: 0.9804749999999843
    validation_tr1: 0.9888888888888889
  - phase: relabel_round_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.030243374
    tr_scores:
      50: 0.9878322440087146
  - phase: student_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 695.7107026200011
    tr_scores:
      1: 0.989375
      10: 0.9865499999999968
      50: 0.9845299999999887
      100: 0.9836874999999824
      200: 0.9820662499999805
    validation_tr1: 0.9875
selected:
  phase: student_2
  checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k50_seed0/pipeline/student_2/ckpt_008000
  validation_tr1: 0.9888888888888889
settings:
  k: 50
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  student_overrides: [loss.self_supervised_weight=0.05, loss.augment_labelled=false]
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
  labels_hash: a33c0942f947f6c9
  config:
    env: pointmass
    phase: teacher
    seed: 0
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
