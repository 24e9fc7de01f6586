# The course's own nanoplus.m (L = 0.086 m, Izz = 3.738e-4) with the gains added, as the
# handout says: the gains reach params; the physical fields keep the grader's values,
# and each one the file set differently is listed.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
scenario_notes:
  hover:
    - '^nanoplus\.m sets arm_length = 0\.086, but the grader flies its own vehicle and passes arm_length = 0\.085 m$'
    - '^nanoplus\.m sets I = \[\[0\.00025, 0, 2\.55e-06\], \[0, 0\.000232, 0\], \[2\.55e-06, 0, 0\.0003738\]\], but'
    - '^nanoplus\.m sets invI = '
# files shared with another case (copied in by the test)
borrow:
  circle.m: column_vectors_four_outputs_passes
  diamond.m: column_vectors_four_outputs_passes
