# A grasping scene file whose static tray-like compound has a flat (volume-less) piece.
gravity: [0, 0, -9.81]
solver_iterations: 150
bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true, friction: 1.0, position: [0, 0, -0.196]}
  - name: tray
    shape: compound
    static: true
    position: [0, 0, -0.19]
    pieces:
      - {shape: box, size: [0.5, 0.5, 0.02]}
      - {shape: convex_mesh, vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0.1, 0.1, 0]]}
robots:
  - {name: gripper, builder: wsg50_gripper}
cameras:
  - {name: wrist, mount: gripper/palm}
