# Hidden: a minimum-snap path through five waypoints of a tilted box.
name: waypoints_box
description: "Minimum-snap path through five waypoints at 1 m/s."
visibility: hidden

trajectory:
  source: reference
  name: waypoints
  params:
    points: [[0, 0, 0], [1, 0, 1], [1, 1, 1.5], [0, 1, 1], [0, 0, 0.5]]
    speed: 1.0

motors: ideal        # the handout's first approximation, as students design

termination:
  t_final: 20
  pos_tol: 0.05
  vel_tol: 0.05
  fly_away_m: 2.0

limits:
  # per-call deadlines in wall time: a controller needs well under 1 ms, but on a busy
  # grading machine one call can wait a few hundred ms for a CPU; the whole run's wall
  # and CPU limits still stop a controller that is slow on every call
  controller_call_s: 1.0
  trajectory_call_s: 1.0
  run_wall_s: 90

scoring:
  points: 10
  max_completion_time_s: 10
  max_rms_error_m: 0.15
  max_path_error_m: 0.12
