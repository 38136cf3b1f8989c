seeds: 2
base:
  scene: {id: cartpol}
axes:
  method:
    ppo: {algorithm: ppo}
