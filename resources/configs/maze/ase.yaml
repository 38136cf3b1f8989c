# ASE (reward-modulated Hebbian learner with Oja's normalization) on the maze battery: Belton,
# Appendix D (α 0.001, eligibility trace δ 0.9, noise σ 0.5, k = 32).
# Original (Table 5): task 1 339 ± 334, task 2 63 ± 65, task 3 332 ± 280 goals.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 32, steps_per_task: 100000, task: battery, max_episode_steps: 100000}
algorithm:
  id: ase
  params: {learning_rate: 0.001, eligibility_decay: 0.9, noise_std: 0.5, adaptive_critic: false, log_interval: 100}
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
