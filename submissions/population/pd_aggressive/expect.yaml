# Tilts 30 deg recovering from the hover's 0.45 m step with perfect motors, 44 deg with the lag
# (motor_lag): above params.maxangle (40 deg), inside the cap of 50 deg that leaves a command
# clamped at maxangle room to overshoot (scenarios/README.md, "Calibration").
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  motor_lag: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
