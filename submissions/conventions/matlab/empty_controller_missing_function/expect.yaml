# An empty controller.m (saved before anything was typed): the sentence gives the first line to write.
verdicts: {hover: missing_function, helix: missing_function, diamond: missing_function}
messages:
  hover: '^controller\.m is empty: write the function in it, starting with the line function \[F, M, trpy, drpy\] = controller\(qd, t, qn, params\)$'
# files shared with another case (copied in by the test)
borrow:
  circle.m: row_vectors_two_outputs_passes
  diamond.m: syms_runtime_error
