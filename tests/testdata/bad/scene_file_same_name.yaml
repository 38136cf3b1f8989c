# Two bodies with one name.
bodies:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0}
  - {name: crate, shape: sphere, size: [0.1], mass: 1.0}
