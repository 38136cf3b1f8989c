# A scene file whose camera has its far plane before its near plane.
gravity: [0, 0, -9.81]
bodies:
  - {name: crate, shape: box, size: [0.1, 0.1, 0.1], mass: 1.0}
cameras:
  - {name: wrist, mount: crate, near: 0.5,
     far: 0.2}
