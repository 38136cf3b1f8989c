behaviors:
  Crawler:
    trainer_type: ppo
    hyperparameters: {batch_size: 64
