# Geometric controller, stiff gains 12/6, attitude 900/60; minimum-jerk at 1.5 m/s.
family: geometric
outcomes:
  cube: ok
  cf_hover: ok
  cf_gusty_line: ok
  cf_zigzag_lag: ok
