# SAC on the simplified grasping task (gripper-spec §1.6 right column, §4 "simplified" column; the
# seed's Table 7.3 row SAC_depth: 91 % / 96 % on floor train / test objects). Actions x, y, yaw with
# the scripted 5 mm descent, close and lift; binary reward. The seed's best row uses a frozen depth
# autoencoder (100 features), which this preset replaces by the Nature CNN on the 1 × 64 × 64 depth
# image (the seed's SAC_depth row; no width channel). [64, 64] ReLU, lr 3e-4, buffer 50 000,
# batch 64, gamma 1.0, tau 0.005, learning_starts 100, train_freq 1, entropy auto, no normalization.
# Curriculum: window 1000, threshold 0.7, 4 steps; h0 goes 0.17 → 0.27 (start_height 0.15 → 0.25
# plus simplified_height_offset 0.02).
scene:
  id: gripper_grasp
  params:
    scene: floor
    task: simplified
    observation: depth
    object_set: random
    object_split: train
    max_episode_steps: 150
    solver_iterations: 150
algorithm:
  id: sac
  params:
    extractor: nature_cnn
    features_dim: 512
    extra_channels: 0
    net_arch: [64, 64]
    activation_fn: relu
    learning_rate: 3.0e-4
    buffer_size: 50000
    batch_size: 64
    gamma: 1.0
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
  normalize_observation: false
  normalize_reward: false
  eval_every: 50000
  eval_episodes: 10
  checkpoint_every: 25000
  curriculum.enabled: true
  curriculum.window: 1000
  curriculum.threshold: 0.7
  curriculum.steps: 4
