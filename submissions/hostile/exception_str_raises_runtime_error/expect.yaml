# an exception whose __str__ raises still gets its class, file and line
verdict: runtime_error
message: '^controller raised Unprintable \(controller\.py line 11\) at t = 0\.100 s$'
concerns: controller
