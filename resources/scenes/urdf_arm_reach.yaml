# URDF reach: RoboDojo's test arm (resources/robots/test_arm.urdf) on a table-height pedestal, its
# tool tip driven to a target drawn uniformly in `target_area` each episode (scene urdf_reach).
# Frames: z up; metres.
gravity: [0, 0, -9.81]
time_step: 0.005              # 200 Hz
solver_iterations: 20

bodies:
  - {name: floor, shape: plane, size: [3, 3], static: true, color: [0.35, 0.37, 0.40, 1]}

robots:
  - name: arm
    builder: urdf
    params: {file: ../robots/test_arm.urdf}
    position: [0, 0, 0]

markers:
  - {name: target_area, kind: area, position: [0.3, 0, 0.45], size: [0.3, 0.5, 0.3]}
