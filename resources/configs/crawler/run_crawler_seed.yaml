# RoboDojo run config imported from resources/configs/crawler/mlagents_crawler_seed.yaml (the ML-Agents
# trainer settings mapped onto ppo, 25 agents) by
#   robodojo train --mlagents-config resources/configs/crawler/mlagents_crawler_seed.yaml --scene crawler --set n_envs=25 --set eval_every=0
# (the run folder's resolved config.yaml). The crawler studies (resources/studies/crawler_*_cycles.yaml) use it.
scene:
  id: crawler
  params:
    scene_file: ""
    max_episode_steps: 1000
    timing: mlagents
    decision_period: 5
    target_speed: 15.0
    random_speed: false
    reward_preset: mlagents
    speed_term: mlagents
    goal_reward: 500.0
    body_pos: always
    body_pos_height: 1.0
    target_radius: 40.0
    agent_spacing: 20.0
    world_mode: shared
algorithm:
  id: ppo
  params:
    learning_rate: 0.0003
    lr_schedule: linear
    lr_floor: 1e-10
    n_steps: 820
    batch_size: 2050
    n_epochs: 3
    gamma: 0.995
    gae_lambda: 0.95
    clip_range: 0.2
    clip_range_schedule: linear
    clip_range_floor: 0.1
    clip_range_vf: 0.0
    normalize_advantage: true
    ent_coef: 0.005
    ent_coef_schedule: linear
    ent_coef_floor: 1e-05
    vf_coef: 0.5
    max_grad_norm: 0.0
    target_kl: 0.0
    net_arch_pi: [512, 512, 512]
    net_arch_vf: [512, 512, 512]
    activation_fn: swish
    ortho_init: true
    mlagents_init: true
    log_std_init: 0.0
reward:
  weights:
    vel_look: 1.0
    encourage: 1.0
    body_pos: 1.0
    goal: 1.0
    fall: 1.0
trainer:
  seed: 1
  steps: 5000000
  n_envs: 25
  normalize_observation: true
  normalize_reward: false
  clip_obs: 5.0
  clip_reward: 10.0
  terminal_reward: 0.0
  reward_scale: 1.0
  reward_bound: 0.0
  eval_every: 0
  eval_episodes: 10
  eval_seed: 1000
  checkpoint_every: 10000
  keep_checkpoints: 3
  log_every: 30000
  record_every_n: 0
  record_best: true
  record_worst: false
  record_latest: true
  record_eval: false
  replay_budget_mb: 100.0
  behaviour_name: Crawler
  curriculum.enabled: false
  curriculum.window: 1000
  curriculum.threshold: 0.7
  curriculum.steps: 8
  curriculum.level: 0.0
