# The gym study's DQN on LunarLander-v3 (Belton, "The Limits of Classical Conditioning", §4 and
# Appendix B; ../shared/specs/gym-study-spec.md §3): AdamW lr 1e-3, weight decay 1e-3, replay
# 200,000, batch 128, target network copied every 1000 steps, plain max over the target network
# (the seed says "double DQN", its code does not), L1 loss, ε linear 1 → 0.1 at 1/40,000 per step
# (so it reaches 0.1 after 36,000 steps), γ 0.99, hidden 128 × 2 ReLU. Unstated in the seed and
# assumed: learning starts after one batch, one update per step, ε starts at 1.
# The seed reports: fastest of the three, 200 within 500 episodes, then a decline.
scene:
  id: lunar_lander
  params: {continuous: false, max_episode_steps: 1000}
algorithm:
  id: dqn
  params:
    learning_rate: 1.0e-3
    optimizer: adamw
    weight_decay: 1.0e-3
    buffer_size: 200000
    batch_size: 128
    learning_starts: 128
    train_freq: 1
    gradient_steps: 1
    target_update_interval: 1000
    tau: 1.0
    gamma: 0.99
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.1
    exploration_steps: 36000
    net_arch: [128, 128]
    normalization: none
    activation_fn: relu
    loss: l1
    double_q: false
    max_grad_norm: 0
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 500000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
