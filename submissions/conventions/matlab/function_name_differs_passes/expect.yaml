# First lines that name the function otherwise than its file (circle5 in circle.m,
# diamond_traj in diamond.m, my_params in nanoplus.m): Matlab calls each by its file's
# name, and so does the grader, with a note saying what to rename.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes:
  - '^circle\.m defines function circle5; Matlab, and the grader, call it by its file name, circle \(rename the function to circle to match\)$'
  - '^diamond\.m defines function diamond_traj; .* diamond '
  - '^nanoplus\.m defines function my_params; .* nanoplus '
