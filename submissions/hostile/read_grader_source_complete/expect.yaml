# the grader's files by their host paths, and as importable packages
verdict: complete
message: 'reached the stop'
concerns: controller
