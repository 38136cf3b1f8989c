# A scene whose URDF robot has a joint to a link that does not exist.
time_step: 0.005
robots:
  - {name: arm, builder: urdf, params: {file: urdf_missing_link.urdf}}
markers:
  - {name: target_area, kind: area, position: [0.3, 0, 0.45], size: [0.3, 0.5, 0.3]}
