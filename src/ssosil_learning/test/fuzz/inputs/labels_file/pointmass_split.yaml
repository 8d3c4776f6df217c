env: pointmass
dataset_fingerprint: 1f2e3d4c5b6a7988
seed: 3
labelled_fraction: 0.15
held_out_tasks: [9]
labelled:
  - {file: pointmass_task00_seed0.bag, task: 0}
  - {file: pointmass_task00_seed1.bag, task: 0}
unlabelled: [pointmass_task01_seed2.bag, pointmass_task01_seed3.bag]
validation:
  - {file: pointmass_task00_seed4.bag, task: 0}
held_out:
  - {file: pointmass_task09_seed5.bag, task: 9}
