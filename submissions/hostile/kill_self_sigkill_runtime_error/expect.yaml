# SIGKILL of itself is refused in every layer set: a SIGKILL the grader did not send is
# then always someone else's, and never the student's way to an ungradable run
verdict: runtime_error
message: 'controller raised PermissionError: \[Errno 1\] Operation not permitted \(controller\.py line 10\) at t = 0\.100 s'
concerns: controller
