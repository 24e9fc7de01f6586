# The helix starts at 3 m/s while the vehicle rests: it falls 0.74 m behind before it catches
# up, beyond the helix's peak-error limit (0.60 m). The constant-speed diamond's corners cost
# accuracy credit, not the pass.
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: threshold_missed, reason: 'Largest position error 0\.7\d+ m is above the threshold 0\.600 m'}
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
