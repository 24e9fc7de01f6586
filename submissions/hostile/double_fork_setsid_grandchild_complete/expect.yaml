# the grandchild dies with the sandbox's pid namespace: no process of the run survives
verdict: complete
message: 'reached the stop'
concerns: controller
