behaviors:
  Crawler:
    reward_signals:
      extrinsic:
        gamma: 1.5
