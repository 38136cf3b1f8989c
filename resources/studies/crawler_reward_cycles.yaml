# The seed article's study 1 (seed 003): three reward cycles of the crawler, 5,000,000 decisions
# each, PPO with ML-Agents' Crawler settings (resources/configs/crawler/mlagents_crawler_seed.yaml,
# imported into the RoboDojo run config run_crawler_seed.yaml by
# `robodojo train --mlagents-config ... --scene crawler`, 25 agents). The seed's reward: the
# speed-and-facing term, the encourage and body-position penalties, +500 at the goal (which ends
# the episode); its Unity defaults for timing (50 Hz, g 9.81).
#   balanced (green): goal 1, vel_look 1;  goal ×2 (orange);  behaviour ×2 (navy).
# The article's results (t_g min / n_s / Δn_s %): 9.158 / 128.3 / −87, 7.432 / 83.51 / −92,
# 7.149 / 149.8 / −85. Roughly an hour and a half per run on the 2-core machine.
name: crawler_reward_cycles
description: >-
  Seed 003 study 1: the crawler's three reward cycles (balanced, goal ×2, behaviour ×2), 5 M
  decisions of 25 agents each; t_g (wall s and decisions to the first goal), n_s (mean decisions to
  the goal over the last 100 goals), Δn_s (% change from the first 100 goals) and f_r (best return).
seeds: 1
use_presets: false
base_config: "${resources}/configs/crawler/run_crawler_seed.yaml"
base:
  scene:
    id: crawler
    params: {timing: seed, reward_preset: seed, goal_reward: 500}
  trainer:
    steps: 5000000
axes:
  cycle:
    balanced: {set: {reward.goal: 1, reward.vel_look: 1}}
    goal_x2: {set: {reward.goal: 2, reward.vel_look: 1}}
    behaviour_x2: {set: {reward.goal: 1, reward.vel_look: 2}}
metrics:
  - {name: t_g_s, source: first_success_wall, column: success}
  - {name: t_g_steps, source: first_success_step, column: success}
  - {name: n_s, source: success_length_last, column: success}
  - {name: dn_s_pct, source: success_length_change, column: success}
  - {name: f_r, source: metrics_max, column: return}
curve:
  column: return
  points: 100
