trajectory: circle
# circle sleeps 0.3 s: as in sleep_past_deadline_timeout, a few ms less on a busy machine
verdict: timeout
message: 'the circle and controller call took 0\.(29|[3-9]\d)\d s at t = 0\.100 s \(deadline 0\.100 s\)'
concerns: circle
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
