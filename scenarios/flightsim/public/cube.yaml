# The course's test_cube: six corners of a 2 m cube from the origin, flown by the student's own
# WaypointTraj and SE3Control on the course's Crazyflie, with the course's stop rule.
name: cube
description: "Your WaypointTraj through six corners of a 2 m cube, flown by your SE3Control."
visibility: public

trajectory:
  source: student
  module: waypoint_traj
  points: [[0, 0, 0], [2, 0, 0], [2, 2, 0], [2, 2, 2], [0, 2, 2], [0, 0, 2]]
  radius: 0.5          # m: the course's tests since 2021

vehicle:
  model: crazyflie

initial_state:
  pos: [0, 0, 0]
  quat: [1, 0, 0, 0]

termination:
  t_final: 60          # s, as the course's tests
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
  # calibrated with grader calibrate on submissions/population-flightsim: the sound members
  # complete in 7.7 to 13.7 s with RMS 0.027 to 0.071 m (the answer key: 11.3 s, 0.039 m); a
  # constant 0.3 m/s trajectory takes 35 s, constant-speed legs with velocity jumps 0.16 m and more
  max_completion_time_s: 30
  max_rms_error_m: 0.1
