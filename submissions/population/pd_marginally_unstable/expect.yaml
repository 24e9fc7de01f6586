# Passes at 500 Hz. At helix_facing's 200 Hz, with the motor lag, the sample delay tipped its
# attitude loop over; with the scenarios' perfect motors it holds there too.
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
