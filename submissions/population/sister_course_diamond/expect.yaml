# Flies its own diamond (corners at +-1) within 2 cm RMS, but it is not the handout's.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: {verdict: spec_failed, reason: 'corner \(0,√2,√2\) missed.*a diamond at ±1'}
  motor_lag: ok
