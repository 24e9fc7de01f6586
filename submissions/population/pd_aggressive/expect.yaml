family: handout_pd
outcomes:
  hover: {verdict: threshold_missed, reason: 'Peak tilt 4\d\.\d+ deg is above the threshold 40'}
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
