# Prints some 117 bytes per controller call and more per trajectory call: stdout_bytes
# measured 978548 on helix (12 % of the 8 MiB output limit; under the 1 MiB limit there was
# before, a 12 s helix instead of 10.5 s got output_limit), 639685 diamond, 103342 hover, 105912 motor_lag,
# 704903 figure_eight, 232073 helix_facing (200 Hz), 270948 payload, 348912 waypoints_box,
# 595256 windy_diamond.
# Checked on the public scenarios (each flight starts an Octave); its hidden outcomes are in
# scenarios/README.md, "Calibration", from grader calibrate on the whole population.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  motor_lag: ok
