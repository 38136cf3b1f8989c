# A range that leaves the parameter's own range.
name: s3
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: float, low: 0.9, high: 1.5}
objective: {source: summary, column: mean_return}
