# The reward section as a number.
scene: {id: cartpole}
reward: 3
