# Control: uniformly random actions on Pong-like with DeepMind's preprocessing (gym study spec §2.4).
# Sanity anchor: a random agent loses about 0:21 (ALE Pong: -20.7); episodes last roughly 760-900 agent
# steps of 4 frames. Observation {4, 84, 84}, actions Discrete(6).
scene:
  id: pong
  params:
    points_to_win: 21
    max_episode_steps: 27000
    repeat_action_probability: 0.0
    noop_max: 30
    frame_skip: 4
    grayscale: true
    screen_size: 84
    frame_stack: 4
    clip_reward_sign: false   # the reward is already -1, 0 or +1 per step (see scenes/pong/README.md)
algorithm:
  id: random
  params: {}
reward:
  weights: {player_point: 1.0, cpu_point: -1.0}
trainer:
  seed: 1
  steps: 20000
  n_envs: 1
  eval_every: 0
  eval_episodes: 1
  checkpoint_every: 0
