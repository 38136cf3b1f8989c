# DQN, 2 layers, on the maze battery: the tuned values of Belton, "The Limits of Classical
# Conditioning", Appendix D (hidden 100 with BatchNorm, AdamW lr 1e-4, weight decay 0.01, memory
# 10,000, batch 64, ε 1 → 0.05 over 100,000 steps, target update every step, k = 8).
# Original (Table 5, 5 mazes × 10 seeds): task 1 3072 ± 386, task 2 230 ± 208, task 3 5021 ± 2647 goals.
# goal_terminal: false is the original code's unbroken stream (a reach bootstraps from the start);
# scenes/maze/README.md, "The DQN gap to the original", measures it.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 8, steps_per_task: 100000, task: battery, max_episode_steps: 100000, goal_terminal: false}
algorithm:
  id: dqn
  params:
    learning_rate: 1.0e-4
    weight_decay: 0.01
    optimizer: adamw
    net_arch: [100]
    normalization: batch_norm
    activation_fn: relu
    buffer_size: 10000
    batch_size: 64
    learning_starts: 64
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1
    target_update_interval: 1
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.05
    exploration_steps: 100000
    max_grad_norm: 0
    log_interval: 100            # one train.csv row per 100 update phases (means); learning is unchanged
    double_q: false
reward:
  weights: {goal_task1: 1.0, goal_task2: 1.0, goal_task3: 1.0, steps_to_goal: 0.0}
trainer:
  seed: 1
  steps: 300000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
