trajectory: circle
verdict: invalid_output
message: 'circle returned pos containing nan at t = 0\.100 s'
concerns: circle
