# The study behind steps_to_goal_maze1.png: four methods on maze 1, 3 seeds, the battery's three
# tasks shortened to 20,000 steps each (the full battery uses 100,000) so it runs in minutes.
# Run:  robodojo study scenes/maze/figures/steps_to_goal_maze1.yaml --out /tmp/stg_maze1
#       robodojo plots --steps-to-goal /tmp/stg_maze1 --out scenes/maze/figures/stg
name: steps_to_goal_maze1
description: Steps to goal on maze 1 over the three tasks (20,000 steps each), 3 seeds.
seeds: 3
use_presets: false
base:
  scene: {params: {maze_file: "${resources}/mazes/maze1.txt", steps_per_task: 20000}}
  trainer:
    steps: 60000
    checkpoint_every: 60000
    keep_checkpoints: 1
    log_every: 0
axes:
  method:
    dqn: {config: "${resources}/configs/maze/dqn.yaml", set: {algorithm.exploration_steps: 20000}}
    reinforce: {config: "${resources}/configs/maze/reinforce.yaml"}
    ase_ace: {config: "${resources}/configs/maze/ase_ace.yaml"}
    random_wall_aware: {config: "${resources}/configs/maze/random_wall_aware.yaml"}
default_metrics: false
metrics:
  - {name: task1_goals, source: metrics_sum, column: reward/goal_task1}
  - {name: task2_goals, source: metrics_sum, column: reward/goal_task2}
  - {name: task3_goals, source: metrics_sum, column: reward/goal_task3}
  - {name: compute_time_s, source: summary, column: wall_time}
curve:
  column: length
  points: 120
