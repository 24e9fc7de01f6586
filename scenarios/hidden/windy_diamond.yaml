# Hidden: a diamond-like helix in a turbulent crosswind, with a downward gust and a
# noisy state estimate. The diamond lies in the yz plane; the wind blows along -y,
# across it, and drag (0.0031 kg/m) pushes the vehicle off its edges.
name: windy_diamond
description: "A 2 m diamond helix along x, in a gusty 3 m/s crosswind, flown on a noisy state estimate."
visibility: hidden

trajectory:
  source: reference
  name: diamond_helix
  params:
    start: [0, 0, 0.5]
    height: 2.0
    length: 1.5
    duration: 10.0

wind:
  velocity: [0, -3.0, 0]     # m/s: from +y
  turbulence: {sigma: 0.7, time_scale: 1.0, seed: 20240205}
  gust: {time: 6.0, duration: 0.4, force: [0, 0, -0.6]}   # N: a third of the weight, downward, on the third edge

sensors:
  seed: 620
  noise: {pos: 0.003, vel: 0.01, euler: 0.003, omega: 0.01}   # m, m/s, rad (0.17 deg), rad/s

# the real world all at once: wind, a gust, a noisy state and the motor lag of section 3.3
motors: first_order

termination:
  t_final: 20
  pos_tol: 0.08        # m: the crosswind alone holds a PD 3 cm downwind
  vel_tol: 0.08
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
  # chosen by bench/robustness_thresholds.py (scenarios/README.md has the figures)
  max_completion_time_s: 15
  max_rms_error_m: 0.076
  max_path_error_m: 0.054
  max_peak_error_m: 0.17
