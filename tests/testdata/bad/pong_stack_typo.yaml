scene:
  id: pong
  params:
    frame_stak: 4
algorithm:
  id: random
