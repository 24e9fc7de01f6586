# Small-angle PD on roll, pitch and yaw (the hover linearisation); minimum-jerk at 0.8 m/s.
family: small_angle_pd
outcomes:
  cube: ok
  cf_hover: ok
  cf_gusty_line: ok
  cf_zigzag_lag: ok
