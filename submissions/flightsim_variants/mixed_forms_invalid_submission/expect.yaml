# the old function form's controller.py left beside the classes
verdict: invalid_submission
message: 'mixes two forms of the assignment: se3_control\.py, waypoint_traj\.py .* beside controller\.py'
