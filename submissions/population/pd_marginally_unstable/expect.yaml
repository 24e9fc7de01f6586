# Passes at 500 Hz; at helix_facing's 200 Hz the sample delay tips its attitude loop over and
# the oscillation grows until it falls.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: {verdict: fly_away, reason: 'the quadrotor fell'}
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
