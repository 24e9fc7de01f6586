# Letting Matlab do the derivatives: syms is the Symbolic Math Toolbox's, which Octave
# lacks; the sentence names the toolbox and what to do instead. (The rest is a stub: a
# constant thrust that never reaches the hover point, a diamond that stays at the origin.)
verdicts: {hover: timeout, helix: runtime_error, diamond: spec_failed}
messages:
  helix: "^circle\\.m line 3: 'syms' undefined \\(syms is part of the Symbolic Math Toolbox, which the grader's GNU Octave does not have: .*\\), at t = 0\\.000 s$"
