# Table 7.3 of the grasping seed (gripper-spec §5): SAC on the simplified task with the frozen
# autoencoder's 100-d latent ("encoder") against the raw depth image through the Nature CNN
# ("depth"), on the floor and table scenes, SAC settings of gripper-spec §4 (simplified column).
#
# Before running: train the encoder once (gripper-spec §2: 18 000 + 2 000 masked-depth images of a
# random agent in the simplified env, test images with test objects), e.g.
#   robodojo autoencoder collect --scene gripper_grasp --set task=simplified \
#     --blank floor,table,tray,gripper --test-set object_split=test \
#     --images 18000 --test-images 2000 --out data/gripper_ae
#   robodojo autoencoder train data/gripper_ae --out resources/encoders/gripper_simplified
# The gripper_grasp scene keys used here (task, scene_layout, observation) follow the spec's
# vocabulary; they are checked against the scene once it is merged (`robodojo study ... --dry-run`).
name: gripper_sac_encoder_vs_depth
description: SAC on the simplified gripper task, encoder latent vs depth CNN, floor and table (Table 7.3).
seeds: 3
base:
  scene:
    id: gripper_grasp
    params: {task: simplified}
  algorithm:
    id: sac
    params:
      learning_rate: 3.0e-4
      buffer_size: 50000
      batch_size: 64
      gamma: 1.0
      tau: 0.005
      learning_starts: 100
      train_freq: 1
      gradient_steps: 1
      net_arch: [64, 64]
  trainer:
    steps: 1000000
    normalize_observation: false
    normalize_reward: false
    eval_every: 50000
    eval_episodes: 10
    checkpoint_every: 25000
    log_every: 0
axes:
  layout:
    floor: {set: {scene.params.scene_layout: floor}}
    table: {set: {scene.params.scene_layout: table}}
  features:
    encoder:
      set:
        scene.params.observation: depth
        trainer.observation: encoder
        trainer.encoder_file: ${resources}/encoders/gripper_simplified/encoder.ae
    depth:
      set:
        scene.params.observation: depth
        trainer.observation: scene
default_metrics: true
