# BDQ on LunarLanderContinuous-v3 through the run's action discretization: the two engine throttles
# (Box [−1, 1]²) cut into 5 pads each, one action branch per engine (MultiDiscrete([5 5])). Our
# settings for a check of BDQ with more than one branch: lr 5e-4, batch 64, buffer 100,000,
# learning_starts 1000, target copy every 1000 steps, per-branch ε 1 → 0.05 over 10 % of the run,
# γ 0.99, shared trunk [128, 128], value and advantage heads [64]. 100,000 steps.
scene:
  id: lunar_lander
  params: {continuous: true, max_episode_steps: 1000}
algorithm:
  id: bdq
  params:
    learning_rate: 5.0e-4
    buffer_size: 100000
    learning_starts: 1000
    batch_size: 64
    train_freq: 1
    gradient_steps: 1
    gamma: 0.99
    target_update_interval: 1000
    exploration_fraction: 0.1
    exploration_final_eps: 0.05
    shared_arch: [128, 128]
    branch_arch: [64]
    value_arch: [64]
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 100000
  n_envs: 1
  discretize_pads: 5
  discretize_mode: branches
  eval_every: 20000
  eval_episodes: 10
  checkpoint_every: 20000
