# An encoder file that does not exist.
scene: {id: gripper_grasp}
algorithm: {id: sac}
trainer:
  observation: encoder
  encoder_file: no_such.ae
