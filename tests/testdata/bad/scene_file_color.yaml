# A colour with five components.
bodies:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0, color: [1, 0, 0, 1, 1]}
