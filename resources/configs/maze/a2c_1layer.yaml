# A2C, 1 layer, on the maze battery: Belton, Appendix D (AdamW lr 0.01, weight decay 0.01, γ 0.99,
# k = 8, episode length 1000).
# Original (Table 5): task 1 1007 ± 740, task 2 40 ± 38, task 3 905 ± 318 goals.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 8, steps_per_task: 100000, task: battery, max_episode_steps: 1000}
algorithm:
  id: a2c
  params: {learning_rate: 0.01, weight_decay: 0.01, gamma: 0.99, net_arch: [], normalization: none, value_loss: l1, log_interval: 100}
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
