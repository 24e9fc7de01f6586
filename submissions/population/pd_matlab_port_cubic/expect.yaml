# Stiff gains: about 38 degrees of tilt recovering from the hover's offset, under the 40 degree
# cap (it failed the former 30 degree cap while passing everything else).
family: handout_pd
outcomes: {hover: ok, helix: ok, diamond: ok, figure_eight: ok, helix_facing: ok, waypoints_box: ok, payload: ok, windy_diamond: ok}
