# the grandchild dies with the sandbox's pid namespace: no process of the run survives
verdict: complete
message: 'reached the stop'
concerns: controller
# the container set refuses fork (seccomp): the import fails on the first os.fork()
container:
  verdict: import_error
  message: 'import of controller failed: PermissionError: \[Errno 1\] Operation not permitted \(controller\.py line 7\)'
  concerns: import of controller
