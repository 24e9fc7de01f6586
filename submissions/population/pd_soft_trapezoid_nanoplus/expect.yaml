# Soft gains pass the handout's paths; the payload it is not told about sags it (kp_z 3.5:
# 18 cm RMS, 9.4 cm off the path against a path limit of 8.8 cm).
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: {verdict: threshold_missed, reason: 'Path error'}
  windy_diamond: ok
