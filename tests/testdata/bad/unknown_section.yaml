scene:
  id: cartpole
trainr:
  steps: 100
