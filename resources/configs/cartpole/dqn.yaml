# DQN on CartPole-v1, RL Baselines3 Zoo's tuned hyperparameters (hyperparams/dqn.yml).
# Goal: mean evaluation return >= 475 over 20 episodes within 50,000 steps.
scene:
  id: cartpole
  params: {max_episode_steps: 500}
algorithm:
  id: dqn
  params:
    learning_rate: 2.3e-3
    batch_size: 64
    buffer_size: 100000
    learning_starts: 1000
    gamma: 0.99
    target_update_interval: 10
    train_freq: 256
    gradient_steps: 128
    exploration_fraction: 0.16
    exploration_final_eps: 0.04
    net_arch: [256, 256]
reward:
  weights: {alive: 1.0}
trainer:
  seed: 1
  steps: 50000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 10000
  eval_episodes: 20
  checkpoint_every: 10000
