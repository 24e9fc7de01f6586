verdict: output_limit
message: 'the child printed more than the limit of 1 MiB during the controller call at t = 0\.100 s'
concerns: controller
