status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it0/pointmass/labels/0e6dac772f18_f15_seed0.yaml
labelled_fraction: 0.15
seed: 0
git_commit: 11aa1f6de69e207aef3afadb74c5f89381339ae7
updated: 2026-12-22T08:34:06Z
seconds_this_run: 1423.831314333
phases:
  - phase: teacher
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/teacher/ckpt_008000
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
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 1.992937714
    tr_scores:
      10: 0.9780864197530864
  - phase: student_1
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 686.763310805997
    tr_scores:
      1: 0.986125
      10: 0.9837124999999967
      50: 0.9814649999999893
      100: 0.9799524999999868
      200: 0.9774318749999863
    validation_tr1: 0.9791666666666666
  - phase: relabel_round_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 4.722444901
    tr_scores:
      10: 0.9890522875816994
  - phase: student_2
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 690.4477315330015
    tr_scores:
      1: 0.987625
      10: 0.986299999999998
      50: 0.9838074999999883
      100: 0.9826837499999839
      200: 0.9808674999999824
    validation_tr1: 0.9930555555555556
  - phase: relabel_round_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.149430752
    tr_scores:
      10: 0.9902142338416848
  - phase: student_3
    dir: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 716.9709817560007
    tr_scores:
      1: 0.98875
      10: 0.9880624999999982
      50: 0.9867124999999893
      100: 0.9860112499999885
      200: 0.9846481249999892
    validation_tr1: 0.9847222222222223
selected:
  phase: student_2
  checkpoint: /work/main/data/repro_it0/pointmass/cpu_f15_aug_k10_seed0/pipeline/student_2/ckpt_008000
  validation_tr1: 0.9930555555555556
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
