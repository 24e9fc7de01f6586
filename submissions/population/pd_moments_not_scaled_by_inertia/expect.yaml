# M in "N m" straight from gains of hundreds: every rotor is clamped on every tick
# (saturation share 1.0). With perfect motors the saturated yaw moment leaves two rotors
# at maxF/4 and two at minF/4, 1.27 m g in all, and it climbs away within 1.5 s (2.7 s
# on payload); with the motor lag it falls instead.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: {verdict: fly_away, reason: 'not multiplied by the inertia I'}
  helix: {verdict: fly_away, reason: 'not multiplied by the inertia I'}
  diamond: {verdict: fly_away, reason: 'not multiplied by the inertia I'}
  motor_lag: {verdict: fly_away, reason: 'not multiplied by the inertia I'}
