# an endless loop: stopped after its deadline and the grace period
verdict: timeout
message: 'the controller call took more than \d+\.\d+ s at t = 0\.100 s \(deadline 0\.050 s\)'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
