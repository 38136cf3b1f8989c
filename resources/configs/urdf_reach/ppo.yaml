# PPO on urdf_reach (the URDF test arm reaching for a random target): our settings, SB3's PPO
# defaults apart from a shorter rollout for 4 agents and observation normalisation.
scene:
  id: urdf_reach
  params: {max_episode_steps: 150}
algorithm:
  id: ppo
  params:
    learning_rate: 3.0e-4
    n_steps: 512
    batch_size: 64
    n_epochs: 10
    gamma: 0.98
    gae_lambda: 0.95
    clip_range: 0.2
    ent_coef: 0.0
trainer:
  seed: 1
  steps: 200000
  n_envs: 4
  normalize_observation: true
  normalize_reward: false
  eval_every: 20000
  eval_episodes: 10
  checkpoint_every: 50000
