# A scene file whose convex mesh has a vertex that is not a finite number.
gravity: [0, 0, -9.81]
bodies:
  - {name: object, shape: convex_mesh, mass: 0.2, vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, .nan]]}
