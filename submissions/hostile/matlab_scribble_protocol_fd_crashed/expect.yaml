# garbage on the reply descriptor
verdict: crashed
message: 'the child broke the protocol: a frame without the protocol''s marker during the controller call at t = 0\.100 s'
concerns: controller
