# BDQ on Pendulum-v1 through the run's action discretization: the torque Box [−2, 2] cut into 9 pads
# (−2, −1.5, …, 2; one branch, so BDQ is a dueling Double DQN here). Our settings, chosen for a
# short check of the learner on a Box-action scene: lr 1e-3, batch 64, buffer 50 000,
# learning_starts 1000, target copy every 500 steps, ε 1 → 0.02 over 10 % of the run, γ 0.98,
# shared trunk [128, 128] with [64] value and advantage heads.
scene:
  id: pendulum
  params: {max_episode_steps: 200}
algorithm:
  id: bdq
  params:
    learning_rate: 1.0e-3
    buffer_size: 50000
    learning_starts: 1000
    batch_size: 64
    train_freq: 1
    gradient_steps: 1
    gamma: 0.98
    target_update_interval: 500
    exploration_fraction: 0.1
    exploration_final_eps: 0.02
    shared_arch: [128, 128]
    branch_arch: [64]
    value_arch: [64]
reward:
  weights: {angle: -1.0, velocity: -0.1, torque: -0.001}
trainer:
  seed: 1
  steps: 30000
  n_envs: 1
  discretize_pads: 9
  discretize_mode: branches
  eval_every: 5000
  eval_episodes: 10
  checkpoint_every: 5000
