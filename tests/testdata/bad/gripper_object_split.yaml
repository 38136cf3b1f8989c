scene:
  id: gripper_grasp
  params:
    object_split: train
    object_ids: [12, 900]
