# One past the last waypoint at t = 8 s: Octave's own words, the file, the line, the time.
verdicts: {hover: ok, helix: ok, diamond: runtime_error}
messages:
  diamond: '^diamond\.m line 14: waypoints\(6,_\): out of bound 5 \(dimensions are 5x3\), at t = 8\.000 s$'
# files shared with another case (copied in by the test)
borrow:
  circle.m: column_vectors_four_outputs_passes
  controller.m: column_vectors_four_outputs_passes
