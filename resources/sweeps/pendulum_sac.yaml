# SAC on pendulum: the learning rate, batch size, target smoothing and network width around RL
# Baselines3 Zoo's preset (resources/configs/pendulum/sac.yaml: lr 1e-3, batch 256, tau 0.005,
# [256, 256]), 10,000 steps per trial (half the preset's budget), the last evaluation's return.
#   robodojo sweep resources/sweeps/pendulum_sac.yaml --workers 2
name: pendulum_sac
description: SAC on pendulum, 16 trials of 10,000 steps; last evaluation return.
base:
  scene: {id: pendulum}
  algorithm: {id: sac}
  trainer:
    steps: 10000
    eval_every: 2500
    eval_episodes: 5
    checkpoint_every: 2500
    log_every: 0
seed: 1
space:
  algorithm.learning_rate: {type: float, low: 3.0e-4, high: 3.0e-3, log: true}
  algorithm.batch_size: {type: categorical, choices: [64, 128, 256]}
  algorithm.tau: {type: float, low: 0.002, high: 0.05, log: true}
  algorithm.net_arch: {type: categorical, choices: [[64, 64], [256, 256]]}
objective: {source: eval_last, column: mean_return}
direction: maximize
sampler: {name: tpe, seed: 1, startup_trials: 6}
pruner: {name: median, startup_trials: 4, warmup_steps: 2500}
trials: 16
