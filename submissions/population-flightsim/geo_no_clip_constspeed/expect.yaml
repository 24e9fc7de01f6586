# Geometric controller that clips nothing (signed square root: negative speeds); constant 2 m/s legs.
family: geometric
outcomes:
  cube: threshold_missed
  cf_hover: ok
  cf_gusty_line: threshold_missed
  cf_zigzag_lag: threshold_missed
