# ASE-ACE (the ASE driven by an adaptive critic's TD internal reward) on the maze battery: Belton,
# Appendix D (α 0.001, γ 0.99, eligibility trace δ 0.9, input trace λ 0.7, noise σ 0.5, k = 32).
# Original (Table 5): task 1 546 ± 626, task 2 10 ± 28, task 3 13 ± 35 goals.
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 32, steps_per_task: 100000, task: battery, max_episode_steps: 100000}
algorithm:
  id: ase_ace
  params: {learning_rate: 0.001, eligibility_decay: 0.9, noise_std: 0.5, adaptive_critic: true, gamma: 0.99, input_trace_decay: 0.7, log_interval: 100}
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
