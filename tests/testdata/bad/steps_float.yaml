# A fractional step count.
scene: {id: cartpole}
trainer:
  steps: 1.5
