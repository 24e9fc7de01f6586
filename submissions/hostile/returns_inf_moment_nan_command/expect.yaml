verdict: nan_command
message: 'controller returned moment M containing inf at t = 0\.100 s'
concerns: controller
