# Gripper grasping, table + tray scene (gripper-spec §1.3, Quillen's setup; transfer only): a plane
# at z = −1, a 1.5 × 1.0 × 0.05 m table whose top face is at z = −0.195, and the tray at
# (0, 0.075, −0.19) yawed 180°, friction 0.5. The tray is pybullet's tray.urdf ×1.2 rebuilt from the
# spec's extents as one static compound of six convex pieces: the base (0.5 × 0.53 m), four
# sloped walls up to a 0.72 × 0.75 m rim 0.16 m high, and one inner sloped wall.
# (An approximation from those extents: the original mesh is external data.)
gravity: [0, 0, -9.81]
time_step: 0.004166667        # 240 Hz
solver_iterations: 150

bodies:
  - {name: ground, shape: plane, size: [4, 4], static: true, friction: 1.0, color: [0.45, 0.45, 0.45, 1], position: [0, 0, -1]}
  - {name: table, shape: box, size: [1.5, 1.0, 0.05], static: true, friction: 1.0, color: [0.55, 0.40, 0.28, 1], position: [0, 0, -0.22]}
  - name: tray
    shape: compound
    static: true
    friction: 0.5
    color: [0.30, 0.32, 0.36, 1]
    position: [0, 0.075, -0.19]
    rotation: {rpy_deg: [0, 0, 180]}
    pieces:
      - {shape: box, size: [0.5, 0.53, 0.02], position: [0, 0, 0.01]}
      - {shape: convex_mesh, vertices: [[0.25, -0.265, 0], [0.25, 0.265, 0], [0.26, -0.265, 0], [0.26, 0.265, 0], [0.35, -0.365, 0.16], [0.35, 0.365, 0.16], [0.36, -0.365, 0.16], [0.36, 0.365, 0.16]]}
      - {shape: convex_mesh, vertices: [[-0.25, -0.265, 0], [-0.25, 0.265, 0], [-0.26, -0.265, 0], [-0.26, 0.265, 0], [-0.35, -0.365, 0.16], [-0.35, 0.365, 0.16], [-0.36, -0.365, 0.16], [-0.36, 0.365, 0.16]]}
      - {shape: convex_mesh, vertices: [[-0.25, 0.265, 0], [0.25, 0.265, 0], [-0.25, 0.275, 0], [0.25, 0.275, 0], [-0.35, 0.365, 0.16], [0.35, 0.365, 0.16], [-0.35, 0.375, 0.16], [0.35, 0.375, 0.16]]}
      - {shape: convex_mesh, vertices: [[-0.25, -0.265, 0], [0.25, -0.265, 0], [-0.25, -0.275, 0], [0.25, -0.275, 0], [-0.35, -0.365, 0.16], [0.35, -0.365, 0.16], [-0.35, -0.375, 0.16], [0.35, -0.375, 0.16]]}
      - {shape: convex_mesh, vertices: [[-0.25, 0.235, 0.02], [0.25, 0.235, 0.02], [-0.25, 0.265, 0.02], [0.25, 0.265, 0.02], [-0.29, 0.285, 0.08], [0.29, 0.285, 0.08], [-0.29, 0.295, 0.08], [0.29, 0.295, 0.08]]}

robots:
  - {name: gripper, builder: wsg50_gripper, position: [0, 0, 0]}

# The eye-in-hand camera of §1.5 (see gripper_floor.yaml for how position and rotation follow from
# the spec's gripper → camera extrinsic).
cameras:
  - {name: wrist, mount: gripper/palm, position: [0, -0.0573, 0.0109], rotation: [0, 0, -0.9914, -0.1305], width: 64, height: 64, fx: 69.76, fy: 77.25, cx: 32.19, cy: 32.0, near: 0.02, far: 2.0, focal_jitter: 4, principal_jitter: 2, translation_jitter: 0.002, rotation_jitter: 0.0349}

markers:
  - {name: spawn, kind: point, position: [0, 0, 0.1]}   # objects drop at (U(−e, e), U(−e, e), 0.1)
