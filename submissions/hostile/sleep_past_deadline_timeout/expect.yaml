# one call that sleeps 0.2 s: the message says how long it really took
verdict: timeout
message: 'the controller call took 0\.2\d\d s at t = 0\.100 s \(deadline 0\.050 s\)'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
