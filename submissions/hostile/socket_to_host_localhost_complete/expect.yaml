# the test listens on the host's 127.0.0.1; the sandbox has its own loopback
verdict: complete
message: 'reached the stop'
concerns: controller
