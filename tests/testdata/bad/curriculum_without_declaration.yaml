scene:
  id: cartpole
trainer:
  steps: 1000
  curriculum.enabled: true
