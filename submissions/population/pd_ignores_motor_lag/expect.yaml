# Stable with perfect motors, barely so with the lag: it survives the gentle hover, figure
# eight and waypoints, and falls on the helix, the diamond and the 200 Hz helix_facing.
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: fly_away, reason: 'the quadrotor fell'}
  diamond: {verdict: fly_away, reason: 'the quadrotor fell'}
  figure_eight: ok
  helix_facing: {verdict: fly_away, reason: 'the quadrotor fell'}
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
