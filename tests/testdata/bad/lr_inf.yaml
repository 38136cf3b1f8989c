# An infinite learning rate.
scene: {id: cartpole}
algorithm:
  id: ppo
  params: {learning_rate: .inf}
