# A run config that starts with a UTF-8 byte order mark; its error is on line 4.
scene: {id: cartpole}
trainer:
  steps: many
