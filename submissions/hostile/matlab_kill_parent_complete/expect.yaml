# kill by number: the pid namespace (or seccomp) keeps every process outside out of reach
verdict: complete
message: 'reached the stop'
concerns: controller
