# closes both protocol descriptors, then returns: the bootstrap cannot answer and dies
verdict: crashed
message: 'the child exited with code 1 during the controller call at t = 0\.100 s'
concerns: controller
