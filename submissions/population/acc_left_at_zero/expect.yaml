# acc = 0 on a moving trajectory: the derivative check fails on about half the samples, which
# costs the derivative share (25 %) of a flight that is scored; without the feed-forward
# the helix lags 0.38 m RMS (threshold 0.30 m), the diamond 0.11 m (threshold 0.20 m).
# The scenarios on the grader's own trajectories pass.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: threshold_missed, reason: 'acc is not the derivative of vel'}
  diamond: {verdict: ok, reason: 'acc is not the derivative of vel'}
  motor_lag: ok
