# A log range starting at zero.
name: s4
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.ent_coef: {type: float, low: 0, high: 0.01, log: true}
objective: {source: summary, column: mean_return}
