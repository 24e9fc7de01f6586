verdict: missing_function
message: 'controller\.py has no function controller\(\)'
concerns: import of controller
