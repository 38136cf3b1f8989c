# The gym study seed's A2C variant (the critic's L1 TD step every step, the actor once per episode) on Pong
# (../shared/specs/gym-study-spec.md §3): AdamW lr 1e-3 without weight decay, γ 0.99, the seed's CNN
# (conv 16@8×8 stride 8 → conv 32@4×4 stride 4 → linear 256) followed by the softmax output; each
# network has its own trunk. ≈ 4 M frames = 1 M agent steps. Pixels scaled by 1/255 (unstated).
# The seed reports: flat at the bottom (−21).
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
  id: a2c
  params:
    extractor: seed_pong
    features_dim: 256
    input_scale: 0.00392156862745098
    net_arch: []
    normalization: none
    activation_fn: relu
    learning_rate: 1.0e-3
    weight_decay: 0.0
    gamma: 0.99
    value_loss: l1
    log_interval: 100
reward:
  weights: {player_point: 1.0, cpu_point: -1.0}
trainer:
  seed: 1
  steps: 1000000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 100000
  keep_checkpoints: 2
