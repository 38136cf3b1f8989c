name: s10
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.gamma: {type: categorical, choices: [0.9, 0.99], low: 0.9}
objective: {source: summary, column: mean_return}
