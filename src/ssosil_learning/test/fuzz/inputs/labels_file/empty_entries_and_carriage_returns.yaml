env: poi2e3d4c5b6a7988
seed: 3
labelled_fraction: 0.15
held_out_tasks: [9]
labelled:
  - {file: pointmaAask00_seed0.bag, task: 0}
  - {file: pointmass_task00_seed1.bag, task: 0}
unlabelled: [p,,,,,,,,,,,,,N4YAML15ParserExc,,,,,,,,,,,,,,,,,,,,,,.bag, tointmass_t,,,,,,,,,,,,,,,,,,,,,,N4YAML15ParserExc,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,AML15ParserExc,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,ask01_seed3.bag]
validation:
  - {file: pointmass_task00_seed4.bag, task: 0}
held_out:
  - {file: pointmass_task09_seed5.bag, task: 9}
