# one call that sleeps 0.2 s: the message says how long it took, the time the machine
# took (queued for a CPU, blocked on a busy disk, which is sampled every 4 ms) not counted:
# the sleep or more, down to a few ms less on a machine that is busy, never past the 1 s
# overrun grace
verdict: timeout
message: 'the controller call took 0\.(19|[2-9]\d)\d s at t = 0\.100 s \(deadline 0\.050 s\)'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
