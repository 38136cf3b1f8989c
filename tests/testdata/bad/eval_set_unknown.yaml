# An evaluation override of a key cartpole does not have.
scene: {id: gripper_grasp}
trainer:
  eval_set: object_splt=validation
