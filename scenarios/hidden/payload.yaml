# Hidden: a payload the controller is not told about. The vehicle carries 20 g more
# than the handout's Nano+ on the Nano+'s own rotors, while the controller's params
# still say 0.176 kg. A controller without integral action flies the whole path
# low: it commands m_told (g + kp_z e) and hangs where that equals m g, e = dm g / (m_told kp_z).
name: payload
description: "A delivery path (up 1.5 m, across 2 m, down 1 m) carrying 20 g that the controller is not told about."
visibility: hidden

trajectory:
  source: reference
  name: waypoints
  params:
    points: [[0, 0, 0], [0, 0, 1.5], [2, 0.5, 1.5], [2, 0.5, 0.5]]
    speed: 1.0

vehicle:
  overrides:
    mass: 0.196                  # kg: the Nano+ (0.176 kg) and a 20 g camera
    # the camera hangs 3 cm below the centre of mass: + 20 g x (3 cm)^2 about x and y
    I: [[2.68e-4, 0, 2.55e-6], [0, 2.50e-4, 0], [2.55e-6, 0, 3.73e-4]]
    # thrust limits are multiples of m g: these keep the Nano+'s own rotors
    # (maxF 4.32 N, minF 0.086 N) instead of rotors that grow with the load
    max_thrust_ratio: 2.244898   # 2.5 x 0.176 / 0.196
    min_thrust_ratio: 0.044898   # 0.05 x 0.176 / 0.196
# No controller_params: the controller is told the handout's Nano+ (0.176 kg, its inertia).

motors: ideal        # the handout's first approximation, as students design

termination:
  t_final: 20
  pos_tol: 0.25        # m: a PD without integral action ends 0.14 m low at kp_z = 8, 0.22 m at kp_z = 5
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
  # chosen by bench/robustness_thresholds.py (scenarios/README.md has the figures)
  max_completion_time_s: 6.7
  max_rms_error_m: 0.19
  max_path_error_m: 0.088
  max_peak_error_m: 0.27
