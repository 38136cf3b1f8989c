# SAC_depth, the full grasping task (gripper-spec §4 SAC "full" column; the seed's Table 7.4 row
# SAC_depth: 100 % random test objects, 95 % wooden blocks on the floor). Nature CNN on the
# 64 × 64 depth image; the width channel's pixel [0, 0] joins the 512 features (513); actor and
# critics [64, 64] ReLU; lr 3e-4, batch 64, gamma 0.99, tau 0.005, learning_starts 100, train_freq 1,
# gradient_steps 1, entropy auto with target −dim A. VecNormalize on observations and rewards
# (clip 10 / 10, per pixel, §2). Curriculum: window 1000, threshold 0.7, 8 steps (§3).
# Buffer: the seed's 1 000 000 transitions of 2 × 64 × 64 floats need 64 GB here (observations and
# next observations are stored), so the preset uses the seed's "50k" size (3.3 GB); raise it with
# --set buffer_size=N where memory allows. Validation objects: --set object_split=validation.
# The seed peaks after ≈100 k steps; this preset is not trained to the end here (see README).
scene:
  id: gripper_grasp
  params:
    scene: floor
    task: full
    reward: shaped
    observation: depth_width
    object_set: random
    object_split: train
    max_episode_steps: 150
    solver_iterations: 150
algorithm:
  id: sac
  params:
    extractor: nature_cnn
    features_dim: 512
    extra_channels: 1
    net_arch: [64, 64]
    activation_fn: relu
    learning_rate: 3.0e-4
    buffer_size: 50000
    batch_size: 64
    gamma: 0.99
    tau: 0.005
    learning_starts: 100
    train_freq: 1
    gradient_steps: 1
    ent_coef_auto: true
reward:
  weights: {time_penalty: 1.0, grasp: 1.0, lift: 1.0, step: 1.0, success: 1.0}
trainer:
  seed: 1
  steps: 1000000
  n_envs: 1
  normalize_observation: true
  normalize_reward: true
  clip_obs: 10.0
  clip_reward: 10.0
  eval_every: 50000
  eval_episodes: 10
  checkpoint_every: 25000
  curriculum.enabled: true
  curriculum.window: 1000
  curriculum.threshold: 0.7
  curriculum.steps: 8
