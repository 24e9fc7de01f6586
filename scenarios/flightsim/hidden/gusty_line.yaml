# Hidden: your WaypointTraj along a straight 3 m line and back up, in a steady 1 m/s wind with a
# gust at 2 s; the same robustness keys as the function form's scenarios.
name: cf_gusty_line
description: "Your WaypointTraj along a line in wind, with a gust."
visibility: hidden

trajectory:
  source: student
  module: waypoint_traj
  points: [[0, 0, 1], [3, 0, 1], [3, 0, 2]]
  radius: 0.5

vehicle:
  model: crazyflie

wind:
  velocity: [0.0, 1.0, 0.0]
  drag_coefficient: 0.002
  gust:
    time: 2.0
    duration: 0.3
    force: [0.0, 0.0, -0.05]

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
  # calibrated on submissions/population-flightsim: sound members 3.6 to 5.0 s (answer key 4.3 s),
  # the constant 0.3 m/s one 14.4 s; RMS 0.129 m passes (velocity jumps), 0.286 m (no clip, 2 m/s) fails
  max_completion_time_s: 10
  max_rms_error_m: 0.15
