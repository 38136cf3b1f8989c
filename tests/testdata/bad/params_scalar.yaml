# scene.params as a number.
scene: {id: cartpole, params: 5}
