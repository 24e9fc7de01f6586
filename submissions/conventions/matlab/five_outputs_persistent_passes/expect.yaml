# Five outputs (the fifth a struct for the student's own plots), persistent state in the
# controller (an integral term) and in circle.m: one Octave per scenario run, so it
# starts afresh each run.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
