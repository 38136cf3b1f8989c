# A run config indented with a tab (YAML forbids tabs in indentation).
scene: {id: cartpole}
trainer:
	steps: 10
