scene:
  id: pong
  params:
    frame_skip: 0
algorithm:
  id: random
