# A hidden layer of zero units.
scene: {id: cartpole}
algorithm:
  id: ppo
  params:
    net_arch_pi: [64, 0]
