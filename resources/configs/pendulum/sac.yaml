# SAC on Pendulum-v1, RL Baselines3 Zoo's hyperparameters (hyperparams/sac.yml): learning rate
# 1e-3 and SB3's SAC defaults otherwise (buffer 1e6, learning_starts 100, batch 256, tau 0.005,
# gamma 0.99, train_freq 1, gradient_steps 1, ent_coef auto, net_arch [256, 256]).
# Goal: mean evaluation return >= -200 over 10 episodes within 20,000 steps.
scene:
  id: pendulum
  params: {max_episode_steps: 200}
algorithm:
  id: sac
  params:
    learning_rate: 1.0e-3
    buffer_size: 1000000
    learning_starts: 100
    batch_size: 256
    tau: 0.005
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1
    ent_coef_auto: true
    ent_coef: 1.0
    net_arch: [256, 256]
reward:
  weights: {angle: -1.0, velocity: -0.1, torque: -0.001}
trainer:
  seed: 1
  steps: 20000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 5000
  eval_episodes: 10
  checkpoint_every: 5000
