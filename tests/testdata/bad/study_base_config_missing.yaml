seeds: 1
base_config: no_such_base.yaml
axes:
  method:
    ppo: {algorithm: ppo}
