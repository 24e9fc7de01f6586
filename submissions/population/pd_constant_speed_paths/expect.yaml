# The helix starts at 3 m/s while the vehicle rests: it falls before it catches up. The
# constant-speed diamond's corners cost accuracy credit, not the pass.
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: fly_away, reason: 'the quadrotor fell'}
  diamond: ok
  figure_eight: ok
  helix_facing: ok
  waypoints_box: ok
  payload: ok
  windy_diamond: ok
