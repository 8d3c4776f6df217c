status: complete
rounds: 3
dataset_dir: /work/main/data/pm800
dataset_fingerprint: 368751acdbe76340
labels_file: /work/main/data/repro_it2/pointmass/labels/0e6dac772f18_f15_seed2.yaml
labelled_fraction: 0.15
seed: 2
git_commit: ea2f97a8a5e9a9c266b91448662e6c08bc7f35ad
updated: 2026-12-22T12:43:37Z
seconds_this_run: 2089.687984736
phases:
  - phase: teacher
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/teacher
    complete: true
    checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/teacher/ckpt_008000
    step: 8000
    compute_seconds: 518.9090972949998
    tr_scores:
      1: 0.97175
      10: 0.9653749999999949
      50: 0.9581099999999847
      100: 0.953759999999976
      200: 0.9477674999999806
    validation_tr1: 0.9722222222222222
  - phase: relabel_round_1
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/relabel_round_1
    complete: true
    step: 0
    compute_seconds: 4.941077067
    tr_scores:
      100: 0.9772458242556282
  - phase: student_1
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_1
    complete: true
    checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_1/ckpt_008000
    step: 8000
    compute_seconds: 701.7793401139994
    tr_scores:
      1: 0.97825
      10: 0.9750124999999918
      50: 0.9704624999999732
      100: 0.9676749999999744
      200: 0.9642856249999769
    validation_tr1: 0.9819444444444444
  - phase: relabel_round_2
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/relabel_round_2
    complete: true
    step: 0
    compute_seconds: 2.131439451
    tr_scores:
      100: 0.9787599854756718
  - phase: student_2
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_2
    complete: true
    checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_2/ckpt_008000
    step: 8000
    compute_seconds: 663.8917278520031
    tr_scores:
      1: 0.982875
      10: 0.9786374999999937
      50: 0.9742124999999761
      100: 0.9717387499999719
      200: 0.9691087499999725
    validation_tr1: 0.9847222222222223
  - phase: relabel_round_3
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/relabel_round_3
    complete: true
    step: 0
    compute_seconds: 2.109670142
    tr_scores:
      100: 0.9793282498184459
  - phase: student_3
    dir: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_3
    complete: true
    checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_3/ckpt_008000
    step: 8000
    compute_seconds: 701.2723244570033
    tr_scores:
      1: 0.984625
      10: 0.9810124999999954
      50: 0.9776474999999799
      100: 0.9765462499999766
      200: 0.9756699999999741
    validation_tr1: 0.9861111111111112
selected:
  phase: student_3
  checkpoint: /work/main/data/repro_it2/pointmass/cpu_f15_aug_k100_seed2/pipeline/student_3/ckpt_008000
  validation_tr1: 0.9861111111111112
settings:
  k: 100
  index: flat
  ivf_lists: 0
  ivf_probe: 16
  neighbours: unlabelled
  warm_start: true
  student_overrides: [loss.self_supervised_weight=0.05, loss.augment_labelled=false]
  teacher_steps: 8000
  student_steps: 8000
  dataset_fingerprint: 368751acdbe76340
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
