# A camera key that does not exist.
gravity: [0, 0, -9.81]
bodies:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0}
cameras:
  - {name: wrist, mount: crate, widht: 64}
