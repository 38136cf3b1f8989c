# SAC on pendulum, the same space as pendulum_sac.yaml, but the objective is how fast it learns:
# the mean return of every training episode of the 10,000 steps (the area under the learning
# curve). pendulum_sac.yaml's last-evaluation objective saturates: the preset already reaches the
# task's optimum by then (README).
#   robodojo sweep resources/sweeps/pendulum_sac_speed.yaml --workers 2
name: pendulum_sac_speed
description: SAC on pendulum, 16 trials of 10,000 steps; mean training episode return (learning speed).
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
objective: {source: metrics_mean, column: return, intermediate: mean_return}
direction: maximize
sampler: {name: tpe, seed: 1, startup_trials: 6}
pruner: {name: median, startup_trials: 4, warmup_steps: 2500}
trials: 16
