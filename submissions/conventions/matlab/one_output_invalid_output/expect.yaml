# function F = controller(...): M is computed but never returned; the sentence gives the
# first line the grader needs.
verdicts: {hover: invalid_output, helix: invalid_output, diamond: invalid_output}
messages:
  hover: '^controller\.m declares 1 output, and the grader needs \[F, M\]: write its first line as function \[F, M, trpy, drpy\] = controller\(qd, t, qn, params\), at t = 0\.000 s$'
# files shared with another case (copied in by the test)
borrow:
  circle.m: row_vectors_two_outputs_passes
  diamond.m: syms_runtime_error
