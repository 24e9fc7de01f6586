# a fork bomb in a child process: stopped by the process limit of the slot's uid;
# the flight goes on, and nothing of it survives the run
verdict: complete
message: 'reached the stop'
concerns: controller
# the container set refuses fork (seccomp): the bomb's first fork raises in the controller
container:
  verdict: runtime_error
  message: 'controller raised PermissionError: \[Errno 1\] Operation not permitted \(controller\.py line 13\) at t = 0\.100 s'
