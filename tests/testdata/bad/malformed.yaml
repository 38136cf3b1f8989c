scene:
  id: cartpole
  params: {max_episode_steps: 100
trainer:
  steps: 100
