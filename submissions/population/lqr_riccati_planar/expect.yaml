# Its yaw error is not wrapped: helix_facing passes because the grader hands the desired yaw
# on wrapped into (-pi, pi], like the measured one.
family: lqr
outcomes: {hover: ok, helix: ok, diamond: ok, figure_eight: ok, helix_facing: ok, waypoints_box: ok, payload: ok, windy_diamond: ok}
