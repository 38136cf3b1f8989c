# A network shape nested in a list.
scene: {id: cartpole}
algorithm:
  id: ppo
  params:
    net_arch_pi: [[64]]
