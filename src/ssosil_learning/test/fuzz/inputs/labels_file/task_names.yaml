env: scene
dataset_fingerprint: "58eb93128d47a1b2"
seed: 0
tasks: [reach_red, "push cube", reach_blue]
labelled_fraction: 0.05
held_out_tasks: [reach_blue]
labelled: [{file: a.bag, task: reach_red}, {file: b.bag, task: push cube}, {file: c.bag, task: 0}]
unlabelled: [e.bag]
validation: []
held_out: [{file: d.bag, task: reach_blue}]
