# A2C (online critic, TD-error advantage), 2 layers, on the maze battery: Belton, Appendix D (hidden
# 100 with LayerNorm, AdamW lr 1e-3, weight decay 0.01, γ 0.99, k = 6, episode length 500).
# Original (Table 5): task 1 1991 ± 1922, task 2 21 ± 61, task 3 1247 ± 1070 goals.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 6, steps_per_task: 100000, task: battery, max_episode_steps: 500}
algorithm:
  id: a2c
  params: {learning_rate: 1.0e-3, weight_decay: 0.01, gamma: 0.99, net_arch: [100], normalization: layer_norm, activation_fn: relu, value_loss: l1, log_interval: 100}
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
