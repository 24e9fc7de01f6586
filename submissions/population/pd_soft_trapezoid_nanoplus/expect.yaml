# Soft gains pass the handout's paths; the payload it is not told about sags it 19 cm RMS,
# past the payload's limits.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: {verdict: threshold_missed, reason: 'RMS error'}
  windy_diamond: ok
