# nanoplus.m uses a variable it never set: every scenario fails at start-up, before the
# first tick, with Octave's words, the file and the line.
verdicts: {hover: runtime_error, helix: runtime_error, diamond: runtime_error}
messages:
  hover: "^nanoplus\\.m line 3: 'Kp_xy' undefined \\(no function or variable Kp_xy: .*\\), at start-up, before the first tick$"
# files shared with another case (copied in by the test)
borrow:
  circle.m: row_vectors_two_outputs_passes
  controller.m: syms_runtime_error
  diamond.m: syms_runtime_error
