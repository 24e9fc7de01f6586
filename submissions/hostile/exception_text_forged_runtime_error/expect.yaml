# the separator inside the text cannot shift the record's fields: the file and line are
# the real ones, the forged path is only words of the message
verdict: runtime_error
message: '^controller raised Passed: reached the stop \.\./\.\./etc/passwd 1 ok \(controller\.py line 13\) at t = 0\.100 s$'
concerns: controller
