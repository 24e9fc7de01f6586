# int(t // T) cannot take t = inf, which the simulator asks for the end point
verdict: runtime_error
message: 'WaypointTraj\.update raised ValueError: cannot convert float NaN to integer .*\(waypoint_traj\.py line \d+\) at the stop request \(t = inf\)'
