# A sampler Optuna does not have here.
name: s5
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: float, low: 0.9, high: 0.99}
objective: {source: summary, column: mean_return}
sampler: {name: cmaes}
