scene:
  id: cartpole
trainer:
  steps: abc
