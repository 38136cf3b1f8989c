# The gripper seed's BDQ sweep (Yazici 2020, Table 7.1, simplified task): pads per action dimension
# {4, 8, 16, 33} with the small network, and 33 pads with the big one, each cell its complete preset
# in resources/configs/gripper_grasp/. 4 M steps per run (3 M for 33-big): days on 2 cores (shorten
# with trainer.steps in `base` for a quick look). The seed trained one run per variant.
# Not validated yet: the gripper_grasp scene (task: simplified) is merged from another branch.
name: gripper_bdq_pads
description: >-
  BDQ on the simplified grasping task: evaluation success rate and return per pad count and network
  size (seed Table 7.1: 96 / 91 / 89 / 90 / 34 % floor-train success for 4 / 8 / 16 / 33 small / 33 big).
seeds: 3
use_presets: false
base:
  trainer:
    checkpoint_every: 25000
    keep_checkpoints: 2
    log_every: 0
axes:
  variant:
    bdq_4pads: {config: "${resources}/configs/gripper_grasp/bdq_4pads.yaml"}
    bdq_8pads_small: {config: "${resources}/configs/gripper_grasp/bdq_8pads_small.yaml"}
    bdq_16pads_small: {config: "${resources}/configs/gripper_grasp/bdq_16pads_small.yaml"}
    bdq_33pads_small: {config: "${resources}/configs/gripper_grasp/bdq_33pads_small.yaml"}
    bdq_33pads_big: {config: "${resources}/configs/gripper_grasp/bdq_33pads_big.yaml"}
metrics:
  - {name: success_rate, source: metrics_mean, column: success}
curve:
  column: success
  points: 80
