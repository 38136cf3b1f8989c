scene:
  id: cartpole
algorithm:
  id: ppp
