# fork and exec, each caught: a submission starts no program, so the stand-ins say so (and
# Octave's own fork, through builtin(), is refused by the filter in every layer set)
verdict: complete
message: 'reached the stop'
concerns: controller
