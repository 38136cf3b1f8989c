# A study file whose level sets the same key twice.
seeds: 3
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo, set: {algorithm.gamma: 0.9, algorithm.gamma: 0.95}}
