# qn is 1 under the grader, as in the course's simulator: everything runs.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  motor_lag: ok
