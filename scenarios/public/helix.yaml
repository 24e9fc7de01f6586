# The handout's circle task: the submission's own circle.py, checked against the
# handout's helix and flown with the submission's controller.
name: helix
description: "Your circle.py: a counter-clockwise helix of radius 5 m from (5, 0, 0), z from 0 to 2.5 m."
visibility: public

trajectory:
  source: student
  module: circle
spec: helix

# perfect motors, the handout's first approximation (section 3.3), which students design
# for; the motor lag is a condition of scenarios of its own, such as public/motor_lag.yaml
motors: ideal
control_rate_hz: 500

termination:
  t_final: 20          # s
  pos_tol: 0.05        # m from the stop that counts as arrived
  vel_tol: 0.05        # m/s that counts as at rest
  min_time: 2.0        # s: no completion before this (a trajectory that never leaves its start
                       # cannot pass by standing still)
  fly_away_m: 2.0      # m from the desired position: the flight has failed

limits:
  # per-call deadlines in wall time: a controller needs well under 1 ms, but on a busy
  # grading machine one call can wait a few hundred ms for a CPU; the whole run's wall
  # and CPU limits still stop a controller that is slow on every call
  controller_call_s: 1.0
  trajectory_call_s: 1.0
  run_wall_s: 90

scoring:
  points: 30
  # thresholds: a completed flight above any of these earns no points
  # (the RMS, path and peak limits separate tracking from not tracking; how accurately is
  # the accuracy credit's to grade: scenarios/README.md, "Calibration")
  max_completion_time_s: 16   # s (the answer key: about 9 s)
  max_rms_error_m: 0.30       # m, against the desired position at the same time
  max_path_error_m: 0.25      # m, distance to the desired path regardless of timing
  max_peak_error_m: 0.60      # m, the largest position error
  # partial credit: 30 % of the points for speed, 20 % for accuracy
  time_credit: {share: 0.3, full_at_s: 10, zero_at_s: 16}
  error_credit: {share: 0.2, full_at_m: 0.03, zero_at_m: 0.20}
