# A top-level key scene files do not have.
gravity: [0, 0, -9.81]
bodys:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0}
