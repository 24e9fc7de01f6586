# the stop request t = inf is part of the API; int(inf) raises OverflowError
trajectory: circle
verdict: runtime_error
message: 'circle raised OverflowError: cannot convert float infinity to integer \(circle\.py line 5\) at the stop request \(t = inf\)'
concerns: circle
