# Geometric controller; constant 0.3 m/s legs, slow enough to miss the completion-time thresholds.
family: geometric
outcomes:
  cube: threshold_missed
  cf_hover: ok
  cf_gusty_line: threshold_missed
  cf_zigzag_lag: threshold_missed
