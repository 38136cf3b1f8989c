# The gym study's A2C on LunarLander-v3 as the seed describes it (Belton, §3.3.3, §4 and Appendix B;
# ../shared/specs/gym-study-spec.md §3, inconsistency 4): a critic taking one L1 TD step every env
# step and a softmax actor updated once per episode on −Σ δ_t log π(a_t|s_t); AdamW lr 1e-3, weight
# decay 0.01, γ 0.99, hidden 128 × 1 for the actor and (unstated, assumed) the critic. The seed
# reports: slower than DPG, "does not converge within 5000 episodes".
scene:
  id: lunar_lander
  params: {continuous: false, max_episode_steps: 1000}
algorithm:
  id: a2c
  params:
    learning_rate: 1.0e-3
    weight_decay: 0.01
    gamma: 0.99
    net_arch: [128]
    normalization: none
    activation_fn: relu
    value_loss: l1
    log_interval: 100
reward:
  weights: {shaping: 1.0, main_engine: 1.0, side_engine: 1.0, crash: 1.0, rest: 1.0}
trainer:
  seed: 1
  steps: 1000000
  n_envs: 1
  normalize_observation: false
  normalize_reward: false
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
