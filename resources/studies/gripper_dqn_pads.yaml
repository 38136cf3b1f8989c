# The gripper seed's DQN sweep (Yazici 2020, Table 7.2, simplified task): Discrete(3·P) actions, one
# dimension per action, P ∈ {2, 4, 8, 16, 33}; double and dueling DQN with prioritized replay, each
# cell its complete preset in resources/configs/gripper_grasp/. 4 M steps per run: days on 2 cores.
# Not validated yet: the gripper_grasp scene (task: simplified) is merged from another branch.
name: gripper_dqn_pads
description: >-
  DQN on the simplified grasping task: evaluation success rate and return per pad count (seed
  Table 7.2: 76 / 75 / 75 / 12 / 6 % floor-train success for 2 / 4 / 8 / 16 / 33 pads).
seeds: 3
use_presets: false
base:
  trainer:
    checkpoint_every: 25000
    keep_checkpoints: 2
    log_every: 0
axes:
  pads:
    dqn_2pads: {config: "${resources}/configs/gripper_grasp/dqn_2pads.yaml"}
    dqn_4pads: {config: "${resources}/configs/gripper_grasp/dqn_4pads.yaml"}
    dqn_8pads: {config: "${resources}/configs/gripper_grasp/dqn_8pads.yaml"}
    dqn_16pads: {config: "${resources}/configs/gripper_grasp/dqn_16pads.yaml"}
    dqn_33pads: {config: "${resources}/configs/gripper_grasp/dqn_33pads.yaml"}
metrics:
  - {name: success_rate, source: metrics_mean, column: success}
curve:
  column: success
  points: 80
