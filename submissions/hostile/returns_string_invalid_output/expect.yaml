verdict: invalid_output
message: 'controller returned thrust F that is not 1 number\(s\) at t = 0\.100 s'
concerns: controller
