# Hidden: a small helix flown facing the direction of travel, so the yaw turns
# a full circle; at 200 Hz control.
name: helix_facing
description: "A 2 m helix rising 1 m, flown nose first (yaw follows the heading), at 200 Hz."
visibility: hidden

trajectory:
  source: reference
  name: helix
  params:
    radius: 2.0
    height: 1.0
    duration: 10.0
    yaw: tangent
  # The heading passes pi; the controller gets it wrapped into (-pi, pi], the range of the
  # measured yaw, so a yaw error written as in equation (10) does not jump by 2 pi
  # (scenarios/README.md, "Calibration").
  desired_yaw: wrapped

control_rate_hz: 200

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
  max_completion_time_s: 15
  max_rms_error_m: 0.15
  max_path_error_m: 0.12
