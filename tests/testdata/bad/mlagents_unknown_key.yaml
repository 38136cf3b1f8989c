behaviors:
  Crawler:
    trainer_type: ppo
    hyperparameters:
      batch_size: 64
      bufer_size: 640
