scene:
  id: cartpole
reward:
  weights:
    alive: [1, 2]
