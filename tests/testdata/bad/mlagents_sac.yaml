behaviors:
  Crawler:
    trainer_type: poca
    hyperparameters:
      batch_size: 64
