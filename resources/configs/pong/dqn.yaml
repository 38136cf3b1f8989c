# Tuned DQN on the Pong-like game (gym study spec §2.3: rl-zoo's Pong DQN, replay 100 k, Adam 1e-4,
# target copied every 1000 steps, update every 4 steps, Huber loss, ε → 0.01), over the Mnih et al.
# 2013 network (16@8×8 s4 → 32@4×4 s2 → 256) on DeepMind's preprocessing, pixels scaled by 1/255 as
# SB3 does. Shortened to the issue's budget of 10 M frames (2.5 M agent steps): replay starts at
# 50 k steps (zoo 100 k) and ε falls over 250 k steps (zoo 1 M of its 10 M). The replay buffer keeps
# the pixels as bytes (100 k stacked observations ≈ 5.6 GB with their successors).
# Goal: a mean score ≥ +15 over the last 100 episodes within 2.5 M steps.
scene:
  id: pong
  params:
    points_to_win: 21
    max_episode_steps: 27000
    repeat_action_probability: 0.0
    noop_max: 30
    frame_skip: 4
    grayscale: true
    screen_size: 84
    frame_stack: 4
    clip_reward_sign: true
algorithm:
  id: dqn
  params:
    extractor: mnih2013
    features_dim: 256
    input_scale: 0.00392156862745098
    net_arch: []
    learning_rate: 1.0e-4
    optimizer: adam
    buffer_size: 100000
    learning_starts: 50000
    batch_size: 32
    train_freq: 4
    gradient_steps: 1
    target_update_interval: 1000
    tau: 1.0
    gamma: 0.99
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.01
    exploration_steps: 250000
    loss: huber
    max_grad_norm: 10.0
    double_q: false
reward:
  weights: {player_point: 1.0, cpu_point: -1.0}
trainer:
  seed: 1
  steps: 2500000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 250000
  eval_episodes: 5
  checkpoint_every: 250000
  keep_checkpoints: 2
