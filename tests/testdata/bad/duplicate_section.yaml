# A run config with two scene sections.
scene: {id: cartpole}
trainer: {steps: 50}
scene: {id: pendulum}
