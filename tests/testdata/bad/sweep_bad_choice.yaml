# A categorical choice outside the parameter's range.
name: s11
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: categorical, choices: [0.9, 2.0]}
objective: {source: summary, column: mean_return}
