seeds: 0
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo}
