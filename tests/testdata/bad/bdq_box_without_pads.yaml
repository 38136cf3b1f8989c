# BDQ on the continuous lunar lander with the discretization switched off (its preset cuts the
# throttles into 5 pads): refused, with the hint.
scene:
  id: lunar_lander
  params: {continuous: true}
algorithm:
  id: bdq
trainer:
  discretize_pads: 0
