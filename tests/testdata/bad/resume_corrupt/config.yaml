scene: {id: cartpole}
