verdict: invalid_output
message: 'controller returned a value that is not \(F, M\) or \(F, M, trpy, drpy\) at t = 0\.100 s'
concerns: controller
