# The gym study's DQN on CartPole-v1 (Belton, "The Limits of Classical Conditioning", §4 and
# Appendix B; ../shared/specs/gym-study-spec.md §3): AdamW lr 1e-3, weight decay 1e-5, memory 20,000,
# target copied every 500 steps, batch 512, γ 0.99, ε 1 → 0.05 linearly at 1/20,000 per step
# (max(1 − t/20,000, 0.05) reaches 0.05 at step 19,000), hidden 50 × 1, no output activation, the
# L1 loss of equation 33 with the plain max over the target network, and a reward of −1 on a crash
# (the crash step's +1 becomes −1: terminal_reward −2; time-limit truncations are not crashes).
# Not in Appendix B, taken from the seed's code: training starts once the memory holds more than
# one batch, one gradient step per env step. The seed reports that DQN sticks at a local optimum.
scene:
  id: cartpole
  params: {max_episode_steps: 500}
algorithm:
  id: dqn
  params:
    learning_rate: 1.0e-3
    optimizer: adamw
    weight_decay: 1.0e-5
    buffer_size: 20000
    batch_size: 512
    learning_starts: 512
    train_freq: 1
    gradient_steps: 1
    target_update_interval: 500
    tau: 1.0
    gamma: 0.99
    exploration_initial_eps: 1.0
    exploration_final_eps: 0.05
    exploration_steps: 19000
    net_arch: [50]
    normalization: none
    activation_fn: relu
    loss: l1
    double_q: false
    max_grad_norm: 0
reward:
  weights: {alive: 1.0}
trainer:
  seed: 1
  steps: 200000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  terminal_reward: -2.0
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
