# Slow and loose: it loses speed credit everywhere and misses the waypoints' RMS limit.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: {verdict: threshold_missed, reason: 'RMS error'}
