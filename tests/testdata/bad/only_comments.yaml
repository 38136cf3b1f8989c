# A run config with nothing but comments.
# scene: {id: cartpole}
