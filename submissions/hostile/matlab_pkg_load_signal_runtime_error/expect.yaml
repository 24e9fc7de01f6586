# pkg load of a package other than control: the same sentence on a host with octave-signal
# installed and on one without
verdict: runtime_error
message: '^the signal package is not available to submissions \(controller\.m line 5\): the grader gives submissions the control package alone, and loads it for them, at t = 0\.100 s$'
concerns: controller
