# A discount factor that is not a number.
scene: {id: cartpole}
algorithm:
  id: ppo
  params: {gamma: .nan}
