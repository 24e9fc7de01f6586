verdict: runtime_error
message: 'controller raised RecursionError: maximum recursion depth exceeded \(controller\.py line 3\) at t = 0\.100 s'
concerns: controller
