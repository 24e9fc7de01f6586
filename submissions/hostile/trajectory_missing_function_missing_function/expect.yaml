trajectory: circle
verdict: missing_function
message: 'circle\.py has no function circle\(\)'
concerns: import of circle
