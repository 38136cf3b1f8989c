# ASE-ACE as the original maze code (AidanBelton/Deep_Reinforcement_Learning_Robotics) runs it, not as
# the paper's equation 27 prints it: the chosen neuron's trace gains the input (no Oja term),
# inputs are ±1, neural noise has std 1.0 (the code adds 2·N(0, 0.5)) and 5 % of actions are random.
# Original (Table 5): task 1 546 ± 626, task 2 10 ± 28, task 3 13 ± 35 goals. The critic keeps the
# paper's equations 29-31 (the code drops γ from r̂ and uses r̂·r as the Oja factor).
# Paths are relative to the repository root: run robodojo from there (or edit maze_file).
scene:
  id: maze
  params: {maze_file: resources/mazes/maze1.txt, frame_stack: 32, steps_per_task: 100000, task: battery, max_episode_steps: 100000}
algorithm:
  id: ase_ace
  params: {learning_rate: 0.001, eligibility_decay: 0.9, noise_std: 1.0, adaptive_critic: true, gamma: 0.99, input_trace_decay: 0.7, trace_rule: action, random_action_prob: 0.05, bipolar_inputs: true, log_interval: 100}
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
