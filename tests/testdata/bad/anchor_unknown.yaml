# An alias of an anchor that was never defined.
scene: {id: cartpole}
trainer:
  steps: *nowhere
