# A mapping used as a key.
scene: {id: cartpole}
trainer:
  ? {steps: 1}
  : 5
