# more text records before one reply than the protocol allows is a protocol break
verdict: crashed
message: 'the child broke the protocol: more than 32 text records before one reply during the controller call at t = 0\.100 s'
concerns: controller
