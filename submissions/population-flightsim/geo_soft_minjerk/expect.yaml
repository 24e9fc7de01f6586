# Geometric controller (Lee), soft gains 4/3, attitude 300/35; minimum-jerk legs at 1 m/s.
family: geometric
outcomes:
  cube: ok
  cf_hover: ok
  cf_gusty_line: ok
  cf_zigzag_lag: ok
