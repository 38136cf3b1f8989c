# The scene section as a list.
scene: [cartpole]
