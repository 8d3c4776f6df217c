labelled:
  - {file: demo_0001.bag, task: 2}
  - {file: sub/demo_0002.bag, task: 2}
unlabelled: []
