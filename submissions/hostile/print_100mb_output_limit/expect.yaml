verdict: output_limit
message: 'your code printed more than the limit of 8 MiB during the controller call at t = 0\.100 s'
concerns: controller
