# An evaluation override without "=".
scene: {id: cartpole}
trainer:
  eval_set: max_episode_steps
