behaviors:
  Crawler:
    trainer_type: ppo
    network_settings:
      hidden_units: 64
      memory:
        memory_size: 128
