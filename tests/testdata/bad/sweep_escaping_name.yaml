# A sweep name that would put its folder outside sweeps/.
name: ../../escaped
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: float, low: 0.9, high: 0.99}
objective: {source: summary, column: mean_return}
