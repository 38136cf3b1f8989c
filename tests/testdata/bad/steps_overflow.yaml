# A step count beyond 64 bits.
scene: {id: cartpole}
trainer:
  steps: 99999999999999999999999
