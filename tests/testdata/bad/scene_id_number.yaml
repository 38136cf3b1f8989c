# A scene id that is a number.
scene: {id: 42}
