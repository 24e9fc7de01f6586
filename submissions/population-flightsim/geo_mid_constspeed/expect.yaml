# Geometric controller, gains 7/4.5; constant 1.2 m/s legs (velocity jumps at each waypoint).
family: geometric
outcomes:
  cube: threshold_missed
  cf_hover: ok
  cf_gusty_line: ok
  cf_zigzag_lag: threshold_missed
