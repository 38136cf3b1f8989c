# A bool given as a number.
scene: {id: cartpole}
trainer:
  normalize_observation: 2
