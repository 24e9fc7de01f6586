# A missing parenthesis: Octave cannot read controller.m, and every scenario says where.
verdicts: {hover: import_error, helix: import_error, diamond: import_error}
messages:
  hover: '^controller\.m line 4: parse error: syntax error: acc = .*\(Octave cannot run controller\.m until this is fixed\)$'
# files shared with another case (copied in by the test)
borrow:
  circle.m: row_vectors_two_outputs_passes
  diamond.m: syms_runtime_error
