# An int range over a float parameter with a fractional step.
name: s15
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.n_epochs: {type: int, low: 1, high: 10, step: 0.5}
objective: {source: summary, column: mean_return}
