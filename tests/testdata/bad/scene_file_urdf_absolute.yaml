# A URDF robot named by an absolute path that does not exist.
robots:
  - {name: arm, builder: urdf, params: {file: /nonexistent/robot.urdf}}
markers:
  - {name: target_area, kind: area, position: [0.3, 0, 0.45], size: [0.3, 0.5, 0.3]}
