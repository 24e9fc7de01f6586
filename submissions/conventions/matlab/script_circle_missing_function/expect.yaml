# circle.m without its function line is a script: the helix cannot call it; the rest is graded.
verdicts: {hover: ok, helix: missing_function, diamond: ok}
messages:
  helix: '^circle\.m is a script, not a function, so the grader cannot call it with arguments: make its first line function desired_state = circle\(t, qn\)$'
# files shared with another case (copied in by the test)
borrow:
  controller.m: column_vectors_four_outputs_passes
  diamond.m: five_outputs_persistent_passes
