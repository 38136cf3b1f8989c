# A run config with Windows line endings and a wrong type on line 4.
scene: {id: cartpole}
trainer:
  seed: x1
