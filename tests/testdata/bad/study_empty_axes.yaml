seeds: 1
base:
  scene: {id: cartpole}
axes: {}
