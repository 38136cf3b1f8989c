name: s12
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space: {}
objective: {source: summary, column: mean_return}
