# The hover of hover.yaml with the handout's motor model (section 3.3): each rotor
# follows its command with d(omega)/dt = km (omega_des - omega), km = 20 1/s, a 50 ms
# time constant. Gains tuned for perfect motors can be too stiff for it; this is where
# a student sees that before the hidden scenarios do.
name: motor_lag
description: "Hold (0, 0, 1) m from the hover's start, with the motor lag of the handout's section 3.3 (km = 20 1/s)."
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

motors: first_order   # the condition this scenario is about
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
  max_completion_time_s: 6    # s, as the hover (scenarios/README.md, "Calibration")
  max_peak_tilt_deg: 50       # deg: params.maxangle and 10 for overshoot, as the hover
