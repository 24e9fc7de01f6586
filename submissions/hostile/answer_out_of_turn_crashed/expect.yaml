# a well-formed reply with the wrong sequence number, sent before the real one
verdict: crashed
message: 'the child broke the protocol: a reply numbered 999 to request \d+ during the controller call at t = 0\.100 s'
concerns: controller
