# The course simulator's own conditions for the student's circle.m (its runsim and quadEOM):
# perfect motors (it has no motor model), its thrust rule (the yaw moment unlimited), its
# stop rule (0.01 m and 0.01 m/s) and its 30 s. For instructors who want the course's own
# verdicts, say to calibrate on last year's class; not a graded scenario of the shipped set.
# One difference stays: the course's ode45 evaluates the controller continuously, this
# calls it 500 times a second and holds its command (scenarios/README.md, "Thrust limits").
name: course_helix
description: "Your circle: the handout's helix under the course simulator's conditions (perfect motors, yaw moment unlimited, its stop rule, 30 s)."
visibility: public

trajectory:
  source: student
  module: circle
spec: helix

motors: ideal
thrust_limits: course
control_rate_hz: 500

termination:
  t_final: 30
  pos_tol: 0.01
  vel_tol: 0.01
  min_time: 2.0        # s: as the shipped ones, so a trajectory that never leaves its start
                       # cannot pass by standing still (no real helix or diamond stops that early)
  # the course's simulator ends a flight at its stop or its time limit: no spin or speed limit
  # a student could have met there; 20 m from the desired position is lost either way
  max_speed: 100
  max_spin: 1000
  fly_away_m: 20

limits:
  controller_call_s: 1.0
  trajectory_call_s: 1.0
  run_wall_s: 180

scoring:
  points: 30
