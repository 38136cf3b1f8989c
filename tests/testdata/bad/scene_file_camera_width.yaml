# A camera a million pixels wide.
gravity: [0, 0, -9.81]
bodies:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0}
cameras:
  - {name: wrist, mount: crate, width: 1000000, height: 64}
