scene:
  id: gripper_grasp
  params:
    object_count: 7
