# Geometric controller returning (4, 1) and (3, 1) columns; minimum-jerk at 1.1 m/s.
family: geometric
outcomes:
  cube: ok
  cf_hover: ok
  cf_gusty_line: ok
  cf_zigzag_lag: ok
