# Crawler: ML-Agents' four-legged Crawler walking to a target (crawler spec §1, §3).
# Frames: x forward, y left, z up; metres, degrees. With the scene's default `timing: mlagents` the
# crawler scene replaces the physics settings below by ML-Agents' (the same values); `timing: file`
# uses them as written.
gravity: [0, 0, -14.715]      # 1.5 × 9.81, CrawlerSettings
time_step: 0.0133333333       # 75 Hz
solver_iterations: 12

bodies:
  - name: floor
    shape: plane
    size: [120, 120]          # drawn extents; the collision plane is infinite
    static: true
    friction: 0.6
    color: [0.55, 0.57, 0.6, 1]
    position: [0, 0, 0]

robots:
  - name: crawler
    builder: crawler
    params:
      body_radius: 0.5
      body_mass: 20
      leg_radius: 0.15
      upper_leg_length: 0.95
      lower_leg_length: 1.5
      upper_leg_mass: 2
      lower_leg_mass: 1
      hip_offset: 0.40
      hip_drop: 0.15
      knee_offset: 0.83
      hip_lift_limits: [-60, 0]
      hip_yaw_limit: 20
      knee_limits: [0, 150]
      drive_spring: 40000
      drive_damper: 5000
      max_force: 20000
      max_speed: 30
    position: [0, 0, 2.15]    # body centre: dropped from 2.15 m, legs straight and horizontal

markers:
  # Targets (1 m cubes) respawn uniformly within target_radius of this area's centre.
  - {name: target_area, kind: area, position: [0, 0, 0.5], size: [80, 80, 1]}

params:
  max_episode_steps: 1000     # decisions (MaxStep 5000 physics steps / decision period 5)
