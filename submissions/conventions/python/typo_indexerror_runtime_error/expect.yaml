# a Matlab habit, 1-based indexing: the sentence quotes Python's words, the file and the line
verdicts: {hover: runtime_error, helix: runtime_error, diamond: runtime_error}
messages:
  hover: '^controller raised IndexError: index 3 is out of bounds for axis 0 with size 3 \(controller\.py line 9\) at t = 0\.000 s$'
