# nanoplus.m designs its gains with lqr (octave-control), as the handout's section 6 asks.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
# files shared with another case (copied in by the test)
borrow:
  circle.m: row_vectors_two_outputs_passes
  diamond.m: local_functions_helper_files_passes
