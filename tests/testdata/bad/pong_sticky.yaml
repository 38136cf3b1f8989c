scene:
  id: pong
  params:
    noop_max: 30
    repeat_action_probability: 1.5
algorithm:
  id: random
