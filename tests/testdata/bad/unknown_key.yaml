scene:
  id: cartpole
algorithm:
  id: ppo
  params:
    learning_rat: 0.001
