# PPO on LunarLander-v3 (discrete), RL Baselines3 Zoo's tuned hyperparameters (hyperparams/ppo.yml,
# LunarLander-v2): n_envs 16, n_steps 1024, batch 64, gae_lambda 0.98, gamma 0.999, n_epochs 4,
# ent_coef 0.01, 1 M steps; SB3's PPO defaults otherwise (learning rate 3e-4, clip 0.2, [64, 64] tanh).
# The zoo reports 242.1 ± 31.8 at 1 M steps. Goal: mean return >= 200 over 100 evaluation episodes.
scene:
  id: lunar_lander
  params: {continuous: false, max_episode_steps: 1000}
algorithm:
  id: ppo
  params:
    learning_rate: 3.0e-4
    n_steps: 1024
    batch_size: 64
    n_epochs: 4
    gamma: 0.999
    gae_lambda: 0.98
    clip_range: 0.2
    ent_coef: 0.01
    vf_coef: 0.5
    max_grad_norm: 0.5
    net_arch_pi: [64, 64]
    net_arch_vf: [64, 64]
    activation_fn: tanh
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 1000000
  n_envs: 16
  normalize_observation: false
  normalize_reward: false
  eval_every: 50000
  eval_episodes: 20
  checkpoint_every: 50000
