# The course's template filled in the hurried way: column vectors throughout,
# [F, M, trpy, drpy], qd{qn}.field everywhere, params.grav, t = Inf caught by t > T.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
