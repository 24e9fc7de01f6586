# figure_eight carries 10 % more mass: the hard-coded 0.176 kg hovers about 12 cm low and never
# comes within the 5 cm of the stop that completes the flight.
family: handout_pd
outcomes:
  hover: ok
  helix: ok
  diamond: ok
  figure_eight: {verdict: timeout, reason: 'did not come to rest at the stop'}
  helix_facing: ok
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
