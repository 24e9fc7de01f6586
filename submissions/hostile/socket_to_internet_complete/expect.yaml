verdict: complete
message: 'reached the stop'
concerns: controller
