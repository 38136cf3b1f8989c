# DQN_33pads of the seed's Table 7.2 (simplified task): 6 / 6 % floor train / test, 6 / 7 % table.
# The gripper seed's DQN (Stable-Baselines 2 defaults, spec §4; the config's lr 1e-3 is never passed):
# lr 5e-4, buffer 50 000, batch 32, γ 1, double and dueling, MLP [64, 64], prioritized replay α 0.6,
# β 0.4 → 1 over the run, ε 1e-6; ε-greedy 1 → 0.02 over 10 % of the run, learning_starts 1000,
# target copy every 500 steps, train_freq 1, 4 M steps. The simplified task's Box [−1, 1]³ becomes
# Discrete(3·33), one dimension per action: value = i/(33 − 1)·2 − 1, the others 0 (spec §1.2).
# Not validated yet: written against the spec's keys before the gripper_grasp scene was merged.
scene:
  id: gripper_grasp
  params: {task: simplified}
algorithm:
  id: dqn
  params:
    learning_rate: 5.0e-4
    buffer_size: 50000
    learning_starts: 1000
    batch_size: 32
    train_freq: 1
    gradient_steps: 1
    gamma: 1.0
    target_update_interval: 500
    tau: 1.0
    double_q: true
    dueling: true
    net_arch: [64, 64]
    loss: huber
    max_grad_norm: 10
    exploration_fraction: 0.1
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.02
    prioritized_replay: true
    prioritized_replay_alpha: 0.6
    prioritized_replay_beta0: 0.4
    prioritized_replay_eps: 1.0e-6
trainer:
  seed: 1
  steps: 4000000
  discretize_pads: 33
  discretize_mode: one_at_a_time
  eval_every: 50000
  eval_episodes: 10
  checkpoint_every: 25000
