# A scene file whose convex mesh has all its points in one plane (no volume).
gravity: [0, 0, -9.81]
bodies:
  - {name: table, shape: box, size: [0.4, 0.8, 0.04], static: true, position: [0.37, 0, 0.7]}
  - {name: object, shape: convex_mesh, mass: 0.2, vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0.1, 0.1, 0]]}
