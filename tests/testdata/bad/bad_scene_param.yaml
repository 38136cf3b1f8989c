scene:
  id: cartpole
  params:
    max_episode_steps: -3
