# A search space over a key PPO does not have.
name: s1
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer: {steps: 1000}
space:
  algorithm.learning_rat: {type: float, low: 1.0e-4, high: 1.0e-3}
objective: {source: summary, column: mean_return}
