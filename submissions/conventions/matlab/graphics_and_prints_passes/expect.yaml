# Debugging plots left in the controller (figure, clf, hold, grid, plot3, labels, drawnow)
# do nothing, and one note per scenario says so; fprintf and disp output reaches the
# report's output section.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
scenario_notes:
  hover:
    - '^figure, clf, hold, grid, plot3, xlabel, ylabel, zlabel, title and drawnow did nothing: the grader has no display'
  helix:
    - 'plot3, .*drawnow did nothing'
stdout:
  hover: 't = 0\.50  z = 0\.\d+  F = '
  helix: 'circle: starting the helix'
# files shared with another case (copied in by the test)
borrow:
  diamond.m: five_outputs_persistent_passes
