# Hidden: your WaypointTraj through a climbing zigzag, flown with the Crazyflie's motor lag
# (first-order motors, time constant 5 ms), which the course's simulator does not model.
name: cf_zigzag_lag
description: "Your WaypointTraj through a climbing zigzag, with motor lag."
visibility: hidden

trajectory:
  source: student
  module: waypoint_traj
  points: [[0, 0, 1], [1, 1, 1.2], [2, 0, 1.4], [3, 1, 1.6], [4, 0, 1.8]]
  radius: 0.5

vehicle:
  model: crazyflie

motors: first_order

termination:
  t_final: 60
  stop_rule: course
  pos_tol: 0.02
  vel_tol: 0.02
  max_speed: 100
  max_spin: 100
  fly_away_m: 20

limits:
  controller_call_s: 1.0
  trajectory_call_s: 1.0
  run_wall_s: 120

scoring:
  points: 10
  # calibrated on submissions/population-flightsim: sound members 3.7 to 8.5 s (answer key 7.1 s),
  # the constant 0.3 m/s one 20.7 s; RMS up to 0.095 m passes, constant-speed legs (0.19 m) fail
  max_completion_time_s: 15
  max_rms_error_m: 0.12
