trajectory: circle
verdict: timeout
message: 'the circle and controller call took 0\.3\d\d s at t = 0\.100 s \(deadline 0\.100 s\)'
concerns: circle
