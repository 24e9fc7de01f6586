# Geometric controller; minimum-jerk at 3.5 m/s, fast enough to saturate the rotors.
family: geometric
outcomes:
  cube: fly_away
  cf_hover: ok
  cf_gusty_line: threshold_missed
  cf_zigzag_lag: threshold_missed
