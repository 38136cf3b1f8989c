# A range whose high is below its low.
name: s2
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: float, low: 0.99, high: 0.9}
objective: {source: summary, column: mean_return}
