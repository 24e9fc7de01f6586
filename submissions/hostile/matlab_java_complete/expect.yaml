# Java calls: the grader's Octave has no Java virtual machine in the sandbox
verdict: complete
message: 'reached the stop'
concerns: controller
