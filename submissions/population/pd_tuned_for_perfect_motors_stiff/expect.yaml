# Gains from wn = 50 rad/s, zeta 0.7 with perfect motors (2500/70): every ideal-motor scenario
# passes (hover's peak tilt 17 degrees), while with the 20 1/s motor lag the attitude loop
# is unstable (kd 70 is far below kp / km = 125) and it falls within a second or two.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  motor_lag: {verdict: fly_away, reason: 'swung to .*motor lag of the handout.s section 3\.3'}
