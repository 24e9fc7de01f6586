# one call that sleeps 0.2 s: the message says how long it really took (at least the sleep;
# more on a loaded machine, never past the 1 s overrun grace)
verdict: timeout
message: 'the controller call took 0\.[2-9]\d\d s at t = 0\.100 s \(deadline 0\.050 s\)'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
