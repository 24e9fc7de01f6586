# The grader's hover: hold (0, 0, 1) after starting 0.45 m away with the nose
# turned 0.3 rad (about 17 degrees) off. Your trajectory modules are not used.
name: hover
description: "Hold (0, 0, 1) m, starting 0.45 m away with a 0.3 rad yaw offset."
visibility: public

trajectory:
  source: reference
  name: hover
  params:
    position: [0.0, 0.0, 1.0]
    yaw: 0.0

initial_state:
  pos: [0.3, -0.2, 0.73]                  # m
  quat: [0.988771, 0.0, 0.0, 0.149438]    # yaw of 0.3 rad

# perfect motors, the handout's first approximation (section 3.3), which students design
# for; the motor lag is a condition of scenarios of its own, such as public/motor_lag.yaml
motors: ideal
control_rate_hz: 500

termination:
  t_final: 10
  min_time: 1.0        # s: arriving earlier does not count
  pos_tol: 0.02
  vel_tol: 0.02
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
  max_completion_time_s: 6    # s (the answer key: about 2.1 s)
  max_peak_tilt_deg: 50       # deg: params.maxangle (40, the tilt the course's vehicle file lets a
                              # controller command) and 10 for the overshoot of a command clamped
                              # there: a real student's clamped PD tilted 40.01 (scenarios/README.md,
                              # "Calibration")
