trajectory: circle
verdict: timeout
message: 'the circle and controller call took 0\.[3-9]\d\d s at t = 0\.100 s \(deadline 0\.100 s\)'
concerns: circle
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
