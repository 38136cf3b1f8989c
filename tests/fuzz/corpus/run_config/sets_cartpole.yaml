scene: {id: cartpole, params: {max_episode_steps: 200}}
algorithm: {id: ppo, params: {n_steps: 64, net_arch_pi: [16, 16]}}
trainer: {seed: 3, steps: 1000, n_envs: 2}
#--set
algorithm.learning_rate=3e-4
n_envs=4
scene.gravity=9.81
trainer.discretize_pads=0
