# The seed article's study 2 (seed 003): the cycle-3 reward (behaviour ×2) with one
# hyperparameter changed from Crawler.yaml (gamma 0.995, 3 layers of 512), 5,000,000 decisions
# each. Each cycle's trainer settings are the shipped ML-Agents file of that cycle
# (resources/configs/crawler/mlagents_crawler_seed_{gamma08,1layer,32units}.yaml), imported into
# the RoboDojo run configs run_crawler_seed_*.yaml by `robodojo train --mlagents-config ...
# --scene crawler` (25 agents). num_layers 1 builds 2 layers (ML-Agents' newer LinearEncoder).
# The article's results (t_g min / n_s / Δn_s % / f_r): 3.21 / 251.8 / −75 / 775.6,
# 6.037 / 129.3 / −87 / 935.3, 12.01 / 143.8 / −86 / 840.
name: crawler_hparam_cycles
description: >-
  Seed 003 study 2: gamma 0.8, num_layers 1, hidden_units 32 on the behaviour ×2 reward, 5 M
  decisions of 25 agents each; t_g, n_s, Δn_s and f_r as in study 1.
seeds: 1
use_presets: false
base:
  scene:
    id: crawler
    params: {timing: seed, reward_preset: seed, goal_reward: 500}
  trainer:
    steps: 5000000
axes:
  cycle:
    gamma_0.8: {config: "${resources}/configs/crawler/run_crawler_seed_gamma08.yaml", set: {reward.goal: 1, reward.vel_look: 2}}
    num_layers_1: {config: "${resources}/configs/crawler/run_crawler_seed_1layer.yaml", set: {reward.goal: 1, reward.vel_look: 2}}
    hidden_units_32: {config: "${resources}/configs/crawler/run_crawler_seed_32units.yaml", set: {reward.goal: 1, reward.vel_look: 2}}
metrics:
  - {name: t_g_s, source: first_success_wall, column: success}
  - {name: t_g_steps, source: first_success_step, column: success}
  - {name: n_s, source: success_length_last, column: success}
  - {name: dn_s_pct, source: success_length_change, column: success}
  - {name: f_r, source: metrics_max, column: return}
curve:
  column: return
  points: 100
