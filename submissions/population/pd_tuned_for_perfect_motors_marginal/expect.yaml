# Attitude 400/22: well damped with perfect motors, just short of kd > kp / km = 20 with the
# motor lag, so the hover's attitude oscillation grows for five seconds before it falls
# (motor_lag at 5.3 s, windy_diamond at 12.8 s). The soft kp_z = 5.2 leaves payload's
# unannounced 20 g 0.209 m RMS against the 0.19 m threshold (10 % over).
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  motor_lag: {verdict: fly_away, reason: 'oscillated with a growing amplitude.*perfect motors'}
