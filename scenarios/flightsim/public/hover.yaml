# The grader's hover on the Crazyflie: your SE3Control alone holds (0, 0, 1) after starting
# 0.3 m away with the nose turned 0.3 rad; your WaypointTraj is not used.
name: cf_hover
description: "Your SE3Control holds (0, 0, 1) m on the Crazyflie, starting 0.3 m away and turned 0.3 rad."
visibility: public

trajectory:
  source: reference
  name: hover
  params:
    position: [0.0, 0.0, 1.0]
    yaw: 0.0

vehicle:
  model: crazyflie

initial_state:
  pos: [0.2, -0.1, 0.8]
  quat: [0.988771, 0.0, 0.0, 0.149438]    # yaw of 0.3 rad

termination:
  t_final: 10
  min_time: 1.0
  stop_rule: course
  pos_tol: 0.02
  vel_tol: 0.02
  max_speed: 100
  max_spin: 100
  fly_away_m: 20

limits:
  controller_call_s: 1.0
  trajectory_call_s: 1.0
  run_wall_s: 90

scoring:
  points: 10
  # calibrated on submissions/population-flightsim (every member settles in 1.3 to 1.8 s; the
  # answer key 1.7 s) and on real SE3Control solutions of the course: a clean one with softer
  # gains settles in 3.7 s, so 5 s fails only a controller three times slower than the key
  max_completion_time_s: 5
  max_peak_tilt_deg: 50
