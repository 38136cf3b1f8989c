seeds: 1
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo}
metrics:
  - {name: ret, source: metrics_median, column: return}
