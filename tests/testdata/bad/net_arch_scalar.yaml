# A network shape given as one number.
scene: {id: cartpole}
algorithm:
  id: ppo
  params:
    net_arch_pi: 64
