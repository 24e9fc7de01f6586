verdict: nan_command
message: '^controller returned thrust F containing NaN, at t = 0\.100 s$'
concerns: controller
