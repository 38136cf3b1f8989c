# A pruner that does not exist.
name: s6
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: float, low: 0.9, high: 0.99}
objective: {source: summary, column: mean_return}
pruner: {name: hyperbands}
