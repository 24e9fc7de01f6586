# A single quintic over the helix peaks at 6.5 m/s and 40 degrees of tilt: about 22 cm RMS,
# which passes with little accuracy credit.
family: handout_pd
outcomes: {hover: ok, helix: ok, diamond: ok, figure_eight: ok, helix_facing: ok, waypoints_box: ok, payload: ok, windy_diamond: ok}
