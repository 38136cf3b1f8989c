# BDQ_4_pads of the seed's Table 7.1 (simplified task): 96 / 94 % floor train / test, 92 / 89 % table.
# The gripper seed's BDQ (bdq_sb, spec §4): shared trunk [64, 64], advantage heads [32] per branch and a
# value head [32]; Adam lr 1e-4, batch 64, buffer 1000000, learning_starts 1000, a hard target copy every
# 1000 steps, train_freq 1, uniform replay (bdq_sb's prioritized_replay_eps = 1e8 makes its PER
# uniform), per-branch ε 1 → 0.1 over 10 % of the run, γ 0.99. The simplified task's Box [−1, 1]³
# (dx, dy, dyaw) is cut into 4 pads per dimension: MultiDiscrete([4 4 4]), a_d = idx_d/(4 − 1)·2 − 1.
# Not validated yet: written against the spec's keys before the gripper_grasp scene was merged.
scene:
  id: gripper_grasp
  params: {task: simplified}
algorithm:
  id: bdq
  params:
    learning_rate: 1.0e-4
    buffer_size: 1000000
    learning_starts: 1000
    batch_size: 64
    train_freq: 1
    gradient_steps: 1
    gamma: 0.99
    target_update_interval: 1000
    double_q: true
    exploration_fraction: 0.1
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.1
    loss: mse
    max_grad_norm: 10
    shared_arch: [64, 64]
    branch_arch: [32]
    value_arch: [32]
    prioritized_replay: false
trainer:
  seed: 1
  steps: 4000000
  discretize_pads: 4
  discretize_mode: branches
  eval_every: 50000
  eval_episodes: 10
  checkpoint_every: 25000
