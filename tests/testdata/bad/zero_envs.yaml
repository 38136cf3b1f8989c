scene:
  id: cartpole
trainer:
  n_envs: 0
