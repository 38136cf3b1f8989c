common: &c {seed: 1, steps: 500}
scene:
  id: maze
  params: {maze_file: maze1.txt}
algorithm: {id: dqn}
trainer:
  <<: *c
  n_envs: 1
