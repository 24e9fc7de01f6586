verdict: invalid_output
message: 'controller returned moment M of the wrong shape \(expected 3 numbers\) at t = 0\.100 s'
concerns: controller
