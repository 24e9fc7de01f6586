verdict: runtime_error
message: 'controller raised RecursionError at t = 0\.100 s'
concerns: controller
