# A study name that is an absolute path.
name: /tmp/escaped
seeds: 1
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo}
