# Does the pendulum SAC sweep's best trial beat the preset? Both at the sweep's budget (10,000
# steps, last evaluation of 5 episodes), on 5 seeds each, so the winner is not just the sweep's
# lucky seed. sweep_best is trial 0 of resources/sweeps/pendulum_sac.yaml (last evaluation),
# speed_best trial 2 of resources/sweeps/pendulum_sac_speed.yaml (mean training return); README.
#   robodojo study resources/studies/pendulum_sac_sweep_check.yaml --jobs 2
name: pendulum_sac_sweep_check
description: SAC on pendulum, the zoo preset against the sweep's best trial, 10,000 steps, 5 seeds each.
seeds: 5
use_presets: false
base:
  trainer:
    steps: 10000
    eval_every: 2500
    eval_episodes: 5
    checkpoint_every: 2500
    log_every: 0
axes:
  params:
    preset: {config: "${resources}/configs/pendulum/sac.yaml"}
    sweep_best:
      config: "${resources}/configs/pendulum/sac.yaml"
      set:
        algorithm.learning_rate: 7.836881129881295e-4
        algorithm.batch_size: 64
        algorithm.tau: 3.207642262709588e-3
        algorithm.net_arch: [256, 256]
    speed_best:
      config: "${resources}/configs/pendulum/sac.yaml"
      set:
        algorithm.learning_rate: 6.647861789041174e-4
        algorithm.batch_size: 128
        algorithm.tau: 1.8152052961038608e-2
        algorithm.net_arch: [256, 256]
default_metrics: false
metrics:
  - {name: last_eval_return, source: eval_last, column: mean_return}
  - {name: best_eval_return, source: eval_best, column: mean_return}
  - {name: final_train_return, source: summary, column: final_mean_return}
spread: 2sem
