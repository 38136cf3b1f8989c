# A run config that gives trainer.steps twice (yaml-cpp would keep both).
scene:
  id: cartpole
trainer:
  steps: 100
  seed: 1
  steps: 200
