steps: 10
optim:
  ? [lr, 2]
  : 1
