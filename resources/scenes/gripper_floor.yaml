# Gripper grasping, floor scene (gripper-spec §1.3, Breyer's training setup): a plane at
# z = −0.196 m and the WSG-50 gripper with its eye-in-hand camera. The gripper_grasp scene drops
# its objects and places the gripper at (0, 0, h0) at every reset.
# Frames: z up; metres. The gripper's slides read 0 at the robot's position.
gravity: [0, 0, -9.81]
time_step: 0.004166667        # 240 Hz
solver_iterations: 150

bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true, friction: 1.0, color: [0.62, 0.62, 0.60, 1], position: [0, 0, -0.196]}

robots:
  - {name: gripper, builder: wsg50_gripper, position: [0, 0, 0]}

# The eye-in-hand camera (§1.5): 64 × 64, K = [69.76, 0, 32.19; 0, 77.25, 32.0], near 0.02, far 2,
# gripper → camera t = (0, 0.0573, 0.0451), q_xyzw = (0, −0.1305, 0.9914, 0). The mount is the palm
# link, whose frame is the palm's centre 0.056 m below the base link and turned by roll π from the
# gripper frame, so position = Rx(π)·t + (0, 0, 0.056) and rotation = q(Rx(π)) ⊗ q_ext (w, x, y, z).
# Per-episode jitter: fx, fy ±4 px; cx, cy ±2 px; 2 mm; 0.0349 rad.
cameras:
  - {name: wrist, mount: gripper/palm, position: [0, -0.0573, 0.0109], rotation: [0, 0, -0.9914, -0.1305], width: 64, height: 64, fx: 69.76, fy: 77.25, cx: 32.19, cy: 32.0, near: 0.02, far: 2.0, focal_jitter: 4, principal_jitter: 2, translation_jitter: 0.002, rotation_jitter: 0.0349}

markers:
  - {name: spawn, kind: point, position: [0, 0, 0.1]}   # objects drop at (U(−e, e), U(−e, e), 0.1)
