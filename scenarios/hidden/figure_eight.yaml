# Hidden: a horizontal figure-eight that climbs 0.5 m, with a heavier vehicle.
name: figure_eight
description: "A 4 m by 2 m figure-eight climbing 0.5 m, carrying 10 % more mass."
visibility: hidden

trajectory:
  source: reference
  name: figure_eight
  params:
    width: 4.0
    depth: 2.0
    climb: 0.5
    duration: 12.0

vehicle:
  overrides:
    mass: 0.1936        # kg: the Nano+ with a 10 % payload

# The controller is told the true mass: without this section it would be told the
# handout's Nano+ (0.176 kg), as in hidden/payload, which tests exactly that.
controller_params:
  mass: 0.1936

motors: ideal        # the handout's first approximation, as students design

termination:
  t_final: 25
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
  max_completion_time_s: 18
  max_rms_error_m: 0.15
  max_path_error_m: 0.12
