verdict: runtime_error
message: 'controller raised ZeroDivisionError: float division by zero \(controller\.py line 6\) at t = 0\.100 s'
detail: 'Traceback \(most recent call last\):(.|\n)*controller\.py", line \d+, in controller(.|\n)*ZeroDivisionError'
concerns: controller
