# The handout's diamond task: the submission's own diamond.py, checked against
# the handout's four corners and flown with the submission's controller.
name: diamond
description: "Your diamond.py: through (0,0,0), (0,√2,√2), (0,0,2√2), (0,−√2,√2) in the yz plane while x goes from 0 to 1, ending at rest at (1, 0, 0)."
visibility: public

trajectory:
  source: student
  module: diamond
spec: diamond

# perfect motors, the handout's first approximation (section 3.3), which students design
# for; the motor lag is a condition of scenarios of its own, such as public/motor_lag.yaml
motors: ideal
control_rate_hz: 500

termination:
  t_final: 20
  pos_tol: 0.05
  vel_tol: 0.05
  min_time: 2.0
  fly_away_m: 2.0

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
  max_completion_time_s: 16   # s (the answer key: about 8 s)
  max_rms_error_m: 0.20       # m, against the desired position at the same time
  max_path_error_m: 0.15      # m, distance to the desired path regardless of timing
  max_peak_error_m: 0.40      # m, the largest position error
  # partial credit: 30 % of the points for speed, 20 % for accuracy
  time_credit: {share: 0.3, full_at_s: 10, zero_at_s: 16}
  error_credit: {share: 0.2, full_at_m: 0.03, zero_at_m: 0.20}
