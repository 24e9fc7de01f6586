verdict: crashed
message: 'the child exited with code 2 during the controller call at t = 0\.100 s'
concerns: controller
