# DQN, 1 layer (a linear Q-function), on the maze battery: Belton, Appendix D's 1-layer column
# (no hidden layer, AdamW lr 0.01, weight decay 0.01, memory 10,000, batch 64, k = 20).
# Original (Table 5): task 1 309 ± 286, task 2 76 ± 50, task 3 612 ± 213 goals.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 20, steps_per_task: 100000, task: battery, max_episode_steps: 100000}
algorithm:
  id: dqn
  params:
    learning_rate: 0.01
    weight_decay: 0.01
    optimizer: adamw
    net_arch: []
    normalization: none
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
