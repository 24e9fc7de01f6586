# Slow and loose: it loses speed credit everywhere and misses the waypoints' RMS limit; with the
# payload it is not told about, or in the wind, it sags too far to ever settle at the stop.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: {verdict: threshold_missed, reason: 'RMS error'}
  payload: {verdict: timeout, reason: 'did not come to rest at the stop'}
  windy_diamond: {verdict: timeout, reason: 'did not come to rest at the stop'}
