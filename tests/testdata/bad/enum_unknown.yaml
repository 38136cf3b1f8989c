# A schedule PPO does not have.
scene: {id: cartpole}
algorithm:
  id: ppo
  params:
    lr_schedule: cosine
