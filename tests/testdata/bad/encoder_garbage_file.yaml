# An encoder file that is not an autoencoder.
scene: {id: gripper_grasp}
algorithm: {id: sac}
trainer:
  observation: encoder
  encoder_file: wrong_type.yaml
