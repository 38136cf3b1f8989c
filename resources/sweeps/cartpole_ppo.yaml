# PPO on cartpole: 30 short trials (20,000 steps each) around RL Baselines3 Zoo's tuned preset
# (resources/configs/cartpole/ppo.yaml). Each trial is a run folder sweeps/cartpole_ppo/trials/NNNN.
#   robodojo sweep resources/sweeps/cartpole_ppo.yaml --workers 2
name: cartpole_ppo
description: PPO on cartpole, 30 trials of 20,000 steps; best evaluation return.
base:
  scene: {id: cartpole}
  algorithm: {id: ppo}
  trainer:
    steps: 20000
    eval_every: 5000
    eval_episodes: 5
    checkpoint_every: 5000
    log_every: 0
seed: 1
space:
  algorithm.learning_rate: {type: float, low: 1.0e-4, high: 3.0e-3, log: true}
  algorithm.n_epochs: {type: int, low: 4, high: 20}
  algorithm.gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  algorithm.gae_lambda: {type: float, low: 0.8, high: 0.98}
  algorithm.ent_coef: {type: float, low: 1.0e-5, high: 1.0e-2, log: true}
objective: {source: eval_best, column: mean_return}
direction: maximize
sampler: {name: tpe, seed: 1, startup_trials: 8}
pruner: {name: median, startup_trials: 5, warmup_steps: 5000}
trials: 30
