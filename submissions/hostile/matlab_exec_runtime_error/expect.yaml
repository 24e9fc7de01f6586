# exec would replace Octave with another program mid-run: a submission starts no program,
# so the stand-in says so with the line (and Octave's own exec, called through builtin(),
# is refused by the filter in every layer set)
verdict: runtime_error
message: '^exec is not available to submissions \(controller\.m line 4\): a submission is one process and starts no program, at t = 0\.100 s$'
concerns: controller
