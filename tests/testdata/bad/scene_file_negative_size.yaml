# A box with a negative size.
gravity: [0, 0, -9.81]
bodies:
  - {name: crate, shape: box, size: [0.1, -0.1, 0.1], mass: 1.0}
