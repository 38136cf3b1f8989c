seeds: 1
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo, sets: {gamma: 0.9}}
