# Gravity with two components.
gravity: [0, -9.81]
