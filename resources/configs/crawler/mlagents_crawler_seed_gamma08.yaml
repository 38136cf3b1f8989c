# Seed study 2, cycle 1 (brown): gamma 0.995 -> 0.8, the rest as mlagents_crawler_seed.yaml.
# An ML-Agents trainer config (the format of ML-Agents' config/ppo/*.yaml), not a RoboDojo run
# config: train it with
#   robodojo train --mlagents-config resources/configs/crawler/mlagents_crawler_seed_gamma08.yaml --scene SCENE
# which prints how every key maps onto ppo and the trainer (core/train/mlagents_config.h).
# Values from the crawler reproduction spec, §1.8 (ML-Agents Crawler.yaml) and §2 (the seed).
behaviors:
  Crawler:
    trainer_type: ppo
    hyperparameters:
      batch_size: 2048
      buffer_size: 20480
      learning_rate: 0.0003
      beta: 0.005
      epsilon: 0.2
      lambd: 0.95
      num_epoch: 3
      learning_rate_schedule: linear
    network_settings:
      normalize: true
      hidden_units: 512
      num_layers: 3
    reward_signals:
      extrinsic:
        gamma: 0.8
        strength: 1.0
    max_steps: 5000000
    time_horizon: 1000
    summary_freq: 30000
