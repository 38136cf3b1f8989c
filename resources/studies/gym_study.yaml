# The gym study of Belton, "The Limits of Classical Conditioning" (§4, Appendix B;
# ../shared/specs/gym-study-spec.md §3): the seed's DQN, "DPG" (REINFORCE without a baseline) and A2C
# variant on LunarLander, CartPole and the Pong-like game with Appendix B's hyperparameters, 10 runs
# per cell (3 for Pong), reported as 100-episode running means with ±1σ bands over the runs, as the
# seed's figures. Each cell is its complete preset resources/configs/<env>/seed_<method>.yaml.
# Lengths: LunarLander DQN 500 k steps, DPG and A2C 1 M; CartPole 200 k; Pong 1 M (≈ 4 M frames).
# Pong cells come last and cost about an hour each; run with --jobs and re-run to resume.
name: gym_study
description: >-
  The seed's gym study: final training return (mean of the last 100 episodes) per cell, mean ± 1σ
  over 10 runs (3 for Pong); curves are 100-episode running means of the return over episodes.
seeds: 10
use_presets: false
base:
  trainer:
    log_every: 0
axes:
  cell_of:
    lunar_lander.dqn: {config: "${resources}/configs/lunar_lander/seed_dqn.yaml"}
    lunar_lander.dpg: {config: "${resources}/configs/lunar_lander/seed_dpg.yaml"}
    lunar_lander.a2c: {config: "${resources}/configs/lunar_lander/seed_a2c.yaml"}
    cartpole.dqn: {config: "${resources}/configs/cartpole/seed_dqn.yaml"}
    cartpole.dpg: {config: "${resources}/configs/cartpole/seed_dpg.yaml"}
    cartpole.a2c: {config: "${resources}/configs/cartpole/seed_a2c.yaml"}
    pong.dqn: {config: "${resources}/configs/pong/seed_dqn.yaml", seeds: 3}
    pong.dpg: {config: "${resources}/configs/pong/seed_dpg.yaml", seeds: 3}
    pong.a2c: {config: "${resources}/configs/pong/seed_a2c.yaml", seeds: 3}
default_metrics: false
metrics:
  - {name: final_train_return, source: summary, column: final_mean_return}
  - {name: episodes, source: summary, column: episodes}
  - {name: mean_episode_length, source: metrics_mean, column: length}
  - {name: compute_time_s, source: summary, column: wall_time}
spread: 1sigma
curve:
  column: return
  x: episodes
  window: 100
  points: 200
