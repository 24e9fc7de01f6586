# a fork bomb: fork is refused in every layer set (a submission is one process), so the
# bomb's first fork raises in the controller
verdict: runtime_error
message: 'controller raised PermissionError: \[Errno 1\] os\.fork is not available to submissions: a submission is one process and starts no program \(threads are fine\) \(controller\.py line 13\) at t = 0\.100 s'
concerns: controller
