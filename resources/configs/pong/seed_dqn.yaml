# The gym study seed's DQN on Pong (Belton, "The Limits of Classical Conditioning", §4 and Appendix B;
# ../shared/specs/gym-study-spec.md §3): AdamW lr 1e-3 without weight decay, replay 100,000, batch 32,
# target network copied every 100 steps, plain max over the target network, L1 loss, ε linear
# 1 → 0.1 at 1/7,500,000 per step (so ε is still 0.87 after the run's 1 M steps), γ 0.99, the seed's
# CNN: conv 16@8×8 stride 8 → conv 32@4×4 stride 4 → linear 256 → 6 Q-values. ≈ 4 M frames = 1 M
# agent steps of DeepMind's preprocessing. Unstated in the seed and assumed: learning starts after one
# batch, one update per step, pixels scaled by 1/255.
# The seed reports: the score stays at −21 with episodes of 762 steps.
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
    extractor: seed_pong
    features_dim: 256
    input_scale: 0.00392156862745098
    net_arch: []
    learning_rate: 1.0e-3
    optimizer: adamw
    weight_decay: 0.0
    buffer_size: 100000
    learning_starts: 32
    batch_size: 32
    train_freq: 1
    gradient_steps: 1
    target_update_interval: 100
    tau: 1.0
    gamma: 0.99
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.1
    exploration_steps: 6750000
    loss: l1
    max_grad_norm: 0
    double_q: false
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
