# BDQ on pendulum with one pad per dimension: refused at the line of the key.
scene:
  id: pendulum
algorithm:
  id: bdq
trainer:
  steps: 100
  discretize_pads: 1
