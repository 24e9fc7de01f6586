verdict: nan_command
message: 'controller returned thrust F containing nan at t = 0\.100 s'
concerns: controller
