# A reward weight for a term cartpole does not have.
scene: {id: cartpole}
reward:
  bogus: 1.0
