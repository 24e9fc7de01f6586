# A sound LQR that never flies: submissions run with numpy only.
family: lqr
outcomes:
  hover: {verdict: import_error, reason: "No module named 'scipy'"}
  helix: {verdict: import_error, reason: "No module named 'scipy'"}
  diamond: {verdict: import_error, reason: "No module named 'scipy'"}
  figure_eight: import_error
  helix_facing: import_error
  waypoints_box: import_error
  payload: import_error
  windy_diamond: import_error
