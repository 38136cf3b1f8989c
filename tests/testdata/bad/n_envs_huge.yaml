# More scene copies than the trainer allows.
scene: {id: cartpole}
trainer:
  n_envs: 1000000
