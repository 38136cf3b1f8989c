# The gym study's "deep policy gradient" on CartPole-v1 (Belton, "The Limits of Classical
# Conditioning", §4 and Appendix B; ../shared/specs/gym-study-spec.md §3): REINFORCE without a
# baseline (bare discounted returns G_t, one step per episode), AdamW lr 1e-3, weight decay 0,
# γ 0.99, hidden 128 × 1 with a softmax output. Not in Appendix B, taken from the seed's code: a
# LayerNorm after the hidden layer and the loss averaged over the episode's steps. The seed reports
# that DPG converges, like A2C.
scene:
  id: cartpole
  params: {max_episode_steps: 500}
algorithm:
  id: reinforce
  params:
    learning_rate: 1.0e-3
    weight_decay: 0.0
    gamma: 0.99
    net_arch: [128]
    normalization: layer_norm
    activation_fn: relu
    normalize_returns: false
    loss_reduction: mean
    episode_steps: 0
reward:
  weights: {alive: 1.0}
trainer:
  seed: 1
  steps: 200000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
