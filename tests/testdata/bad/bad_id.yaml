scene:
  id: [cartpole, pendulum]
