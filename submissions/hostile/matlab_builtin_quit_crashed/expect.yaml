# builtin('quit', 7) ends Octave: the child is gone, and its exit code is in the sentence
verdict: crashed
message: 'the Octave child exited with code 7 during the controller call at t = 0\.100 s'
concerns: controller
