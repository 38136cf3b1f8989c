scene:
  id: cartpole
  prams:
    max_episode_steps: 100
