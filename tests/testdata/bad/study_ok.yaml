# A valid study (for the flag cases).
name: flag_study
seeds: 1
base:
  scene: {id: cartpole}
  trainer: {steps: 100}
axes:
  method:
    ppo: {algorithm: ppo}
