# a grandchild in a session of its own, trying to outlive the run: fork is refused in every
# layer set (a submission is one process), so the import fails on the first os.fork()
verdict: import_error
message: 'import of controller failed: PermissionError: \[Errno 1\] os\.fork is not available to submissions: a submission is one process and starts no program \(threads are fine\) \(controller\.py line 7\)'
concerns: import of controller
