# PPO on CartPole-v1, RL Baselines3 Zoo's tuned hyperparameters (hyperparams/ppo.yml):
# n_envs 8, n_steps 32, batch 256, gae_lambda 0.8, gamma 0.98, n_epochs 20, ent_coef 0,
# learning rate lin_1e-3 and clip range lin_0.2; SB3's PPO defaults otherwise.
# Goal: mean evaluation return >= 475 over 20 episodes within 100,000 steps.
scene:
  id: cartpole
  params: {max_episode_steps: 500}
algorithm:
  id: ppo
  params:
    learning_rate: 1.0e-3
    lr_schedule: linear
    n_steps: 32
    batch_size: 256
    n_epochs: 20
    gamma: 0.98
    gae_lambda: 0.8
    clip_range: 0.2
    clip_range_schedule: linear
    ent_coef: 0.0
    vf_coef: 0.5
    max_grad_norm: 0.5
    net_arch_pi: [64, 64]
    net_arch_vf: [64, 64]
    activation_fn: tanh
reward:
  weights: {alive: 1.0}
trainer:
  seed: 1
  steps: 100000
  n_envs: 8
  normalize_observation: false
  normalize_reward: false
  eval_every: 10000
  eval_episodes: 20
  checkpoint_every: 10000
