# PPO on Pendulum-v1, after RL Baselines3 Zoo's tuned hyperparameters (hyperparams/ppo.yml):
# n_envs 4, n_steps 1024, gae_lambda 0.95, gamma 0.9, n_epochs 10, ent_coef 0, learning rate
# 1e-3, clip range 0.2, 100,000 steps. The Zoo also uses gSDE (use_sde, sde_sample_freq 4),
# which this PPO does not have.
scene:
  id: pendulum
  params: {max_episode_steps: 200}
algorithm:
  id: ppo
  params:
    learning_rate: 1.0e-3
    n_steps: 1024
    batch_size: 64
    n_epochs: 10
    gamma: 0.9
    gae_lambda: 0.95
    clip_range: 0.2
    ent_coef: 0.0
    vf_coef: 0.5
    max_grad_norm: 0.5
reward:
  weights: {angle: -1.0, velocity: -0.1, torque: -0.001}
trainer:
  seed: 1
  steps: 100000
  n_envs: 4
  normalize_observation: false
  normalize_reward: false
  eval_every: 10000
  eval_episodes: 10
  checkpoint_every: 10000
