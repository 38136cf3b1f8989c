# A study name that would put its folder two levels up.
name: ../../escaped
seeds: 1
base:
  scene: {id: cartpole}
axes:
  method:
    ppo: {algorithm: ppo}
