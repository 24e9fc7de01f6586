# The typo's feed-forward grows as t^3 grows past 8 and flings the helix off its path at
# 7.5 s; the crash comes first and the derivative check's sentence follows it.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: fly_away, reason: 'acc is not the derivative of vel'}
  diamond: ok
  motor_lag: ok
