# Freezing the motion by multiplying with (t < T): at the stop request, t = Inf, sin(Inf)
# is NaN and NaN * 0 is NaN. The helix fails with the field, the value and the time; the
# other scenarios do not use circle.m.
verdicts: {hover: ok, helix: invalid_output, diamond: ok}
messages:
  helix: '^circle returned vel containing NaN, at the stop request \(t = Inf\)$'
# files shared with another case (copied in by the test)
borrow:
  controller.m: column_vectors_four_outputs_passes
  diamond.m: column_vectors_four_outputs_passes
