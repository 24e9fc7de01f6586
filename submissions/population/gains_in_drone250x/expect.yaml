# drone250x.m is a helper file nobody calls, so params has no k: runtime_error at the first
# tick of every scenario, with a sentence that names both files. (With the file renamed
# nanoplus.m it passes all nine.)
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: {verdict: runtime_error, reason: 'drone250x.m sets params.k.*nanoplus.m'}
  helix: {verdict: runtime_error, reason: 'drone250x.m sets params.k.*nanoplus.m'}
  diamond: {verdict: runtime_error, reason: 'drone250x.m sets params.k.*nanoplus.m'}
  motor_lag: {verdict: runtime_error, reason: 'drone250x.m sets params.k.*nanoplus.m'}
