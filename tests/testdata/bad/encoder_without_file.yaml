# An encoder observation without an encoder file.
scene: {id: gripper_grasp}
algorithm: {id: sac}
trainer:
  observation: encoder
