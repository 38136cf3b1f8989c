scene:
  id: cartpole
trainer:
  n_env: 4
