family: handout_pd
outcomes: {hover: ok, helix: ok, diamond: ok, figure_eight: ok, helix_facing: ok, waypoints_box: ok, payload: ok, windy_diamond: ok}
