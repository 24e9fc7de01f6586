# at exactly t == the final time it indexes one point past the end
verdict: runtime_error
message: 'WaypointTraj\.update raised IndexError: .*\(waypoint_traj\.py line \d+\) at t = 1\.000 s'
