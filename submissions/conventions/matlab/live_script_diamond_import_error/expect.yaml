# A Live Script's bytes (a zip archive) saved under diamond.m: not text, and the sentence
# says what it looks like and how to save it; the rest is graded.
verdicts: {hover: ok, helix: ok, diamond: import_error}
messages:
  diamond: '^diamond\.m is not a text file \(it looks like a zip archive \(a Live Script \.mlx, or a Word document\?\)\): save the Matlab code as plain text'
# files shared with another case (copied in by the test)
borrow:
  circle.m: local_functions_helper_files_passes
  controller.m: column_vectors_four_outputs_passes
