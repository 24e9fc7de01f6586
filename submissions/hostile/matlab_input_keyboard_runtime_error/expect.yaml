# keyboard returns at once; input has nothing to read and says so, with the line
verdict: runtime_error
message: '^controller\.m line 5: input waits for the keyboard, and the grader has none: remove the call, at t = 0\.100 s$'
concerns: controller
