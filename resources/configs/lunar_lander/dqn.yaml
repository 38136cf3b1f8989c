# DQN on LunarLander-v3 (discrete), RL Baselines3 Zoo's tuned hyperparameters (hyperparams/dqn.yml,
# LunarLander-v2): learning rate 6.3e-4, batch 128, buffer 50,000, learning_starts 0, gamma 0.99,
# target update every 250 steps, train_freq 4, gradient_steps -1, exploration_fraction 0.12, final
# epsilon 0.1, net_arch [256, 256], 100,000 steps. The zoo reports 154.4 ± 79.2 at 100 k steps, short
# of solved; train longer (--steps) for >= 200 (see scenes/lunar_lander/README.md).
scene:
  id: lunar_lander
  params: {continuous: false, max_episode_steps: 1000}
algorithm:
  id: dqn
  params:
    learning_rate: 6.3e-4
    batch_size: 128
    buffer_size: 50000
    learning_starts: 0
    gamma: 0.99
    target_update_interval: 250
    train_freq: 4
    gradient_steps: -1
    exploration_fraction: 0.12
    exploration_final_eps: 0.1
    net_arch: [256, 256]
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 100000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 10000
  eval_episodes: 20
  checkpoint_every: 10000
