# Commands each rotor ahead of its lag by 1/km of its change: with perfect motors it is told
# km = inf and leads by nothing, so it flies the perfect-motor scenarios as a plain PD.
family: handout_pd
outcomes: {hover: ok, helix: ok, diamond: ok, motor_lag: ok, figure_eight: ok, helix_facing: ok, waypoints_box: ok,
           payload: ok, windy_diamond: ok}
