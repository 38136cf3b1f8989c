engine_settings:
  time_scale: 20
