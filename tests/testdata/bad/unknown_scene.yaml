scene:
  id: cartpol
