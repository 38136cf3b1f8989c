# SAC on LunarLanderContinuous-v3, RL Baselines3 Zoo's tuned hyperparameters (hyperparams/sac.yml,
# LunarLanderContinuous-v2): batch 256, buffer 1e6, ent_coef auto, gamma 0.99, tau 0.01,
# train_freq 1, gradient_steps 1, learning_starts 10,000, net_arch [400, 300], 500,000 steps.
# The zoo's learning rate is lin_7.3e-4; our SAC has no schedule, so it stays at 7.3e-4.
# The zoo reports 260.4 ± 65.5 at 500 k steps. Not trained here yet.
scene:
  id: lunar_lander
  params: {continuous: true, max_episode_steps: 1000}
algorithm:
  id: sac
  params:
    learning_rate: 7.3e-4
    buffer_size: 1000000
    learning_starts: 10000
    batch_size: 256
    tau: 0.01
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1
    ent_coef_auto: true
    net_arch: [400, 300]
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 500000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 25000
  eval_episodes: 10
  checkpoint_every: 25000
