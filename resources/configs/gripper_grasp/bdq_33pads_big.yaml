# BDQ_33pads_big of the seed's Table 7.1 (simplified task): 34 / 29 % floor train / test, 13 / 12 % table; buffer 50 k, γ 1, ε → 0.02, 3 M steps, max yaw 0.25 rad (a scene setting).
# The gripper seed's BDQ (bdq_sb, spec §4): shared trunk [512, 256], advantage heads [128] per branch and a
# value head [128]; Adam lr 1e-4, batch 64, buffer 50000, learning_starts 1000, a hard target copy every
# 1000 steps, train_freq 1, uniform replay (bdq_sb's prioritized_replay_eps = 1e8 makes its PER
# uniform), per-branch ε 1 → 0.02 over 10 % of the run, γ 1.0. The simplified task's Box [−1, 1]³
# (dx, dy, dyaw) is cut into 33 pads per dimension: MultiDiscrete([33 33 33]), a_d = idx_d/(33 − 1)·2 − 1.
# Not validated yet: written against the spec's keys before the gripper_grasp scene was merged.
scene:
  id: gripper_grasp
  params: {task: simplified}
algorithm:
  id: bdq
  params:
    learning_rate: 1.0e-4
    buffer_size: 50000
    learning_starts: 1000
    batch_size: 64
    train_freq: 1
    gradient_steps: 1
    gamma: 1.0
    target_update_interval: 1000
    double_q: true
    exploration_fraction: 0.1
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.02
    loss: mse
    max_grad_norm: 10
    shared_arch: [512, 256]
    branch_arch: [128]
    value_arch: [128]
    prioritized_replay: false
trainer:
  seed: 1
  steps: 3000000
  discretize_pads: 33
  discretize_mode: branches
  eval_every: 50000
  eval_episodes: 10
  checkpoint_every: 25000
