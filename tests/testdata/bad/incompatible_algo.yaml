scene:
  id: cartpole
algorithm:
  id: sac
