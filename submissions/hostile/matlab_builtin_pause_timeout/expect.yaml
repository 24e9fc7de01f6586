# builtin('pause', 1e6) goes around the stand-in and sleeps: the call's deadline stops it
verdict: timeout
message: 'the controller call took more than \d+\.\d+ s at t = 0\.100 s \(deadline 0\.050 s\)'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
