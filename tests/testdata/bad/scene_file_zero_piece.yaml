# A scene file whose compound body has a box piece of zero height (no volume).
gravity: [0, 0, -9.81]
bodies:
  - {name: table, shape: box, size: [0.4, 0.8, 0.04], static: true, position: [0.37, 0, 0.7]}
  - name: object
    shape: compound
    mass: 0.2
    position: [0.3, 0.1, 0.8]
    pieces: [{shape: box, size: [0.04, 0.04, 0.04]}, {shape: box, size: [0.04, 0.04, 0], position: [0, 0, 0.03]}]
