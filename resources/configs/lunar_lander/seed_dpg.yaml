# The gym study's "deep policy gradient" on LunarLander-v3 (Belton, §4 and Appendix B;
# ../shared/specs/gym-study-spec.md §3): REINFORCE without a baseline (bare discounted returns, one
# step per episode), AdamW lr 1e-3, weight decay 0, γ 0.99, hidden 128 × 1 with a softmax output,
# and the seed's reward edit for this cell: rewards scaled into [−1, 1] — here by the fixed factor
# 1/140 of the seed's code with a clip at ±1 as a guard (trainer reward_scale / reward_bound; the
# learner sees the scaled reward, metrics keep the scene's). From the seed's code: a LayerNorm after
# the hidden layer and the loss averaged over the episode. The seed reports: rises almost
# monotonically to an asymptote.
scene:
  id: lunar_lander
  params: {continuous: false, max_episode_steps: 1000}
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
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 1000000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  reward_scale: 0.00714285714
  reward_bound: 1.0
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
