behaviors:
  Left:
    max_steps: 100
  Right:
    max_steps: 200
