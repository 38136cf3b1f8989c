#--set
scene.id=pendulum
algorithm.id=sac
reward.weights.cost=1.0
trainer.eval_set=
