scene:
  id: cartpole
algorithm:
  id: ppo
  params:
    gamma: 1.5
