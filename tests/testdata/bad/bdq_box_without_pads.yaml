# BDQ on the continuous lunar lander without discretizing its Box action: refused, with the hint.
scene:
  id: lunar_lander
  params: {continuous: true}
algorithm:
  id: bdq
