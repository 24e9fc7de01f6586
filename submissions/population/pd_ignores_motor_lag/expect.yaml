# Stable with perfect motors, barely so with the lag: with the scenarios' perfect motors it
# flies everything; the two that fly the lag (motor_lag's hover and the hidden windy diamond)
# are gentle enough for it to survive. It fell on the helix, the diamond and the 200 Hz
# helix_facing when those flew the lag too.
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
