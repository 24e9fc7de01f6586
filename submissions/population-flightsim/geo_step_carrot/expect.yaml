# Geometric controller; a step 'carrot' trajectory that jumps to the next waypoint every 2 s: spec_failed where the course's tests pass it.
family: geometric
outcomes:
  cube: spec_failed
  cf_hover: ok
  cf_gusty_line: spec_failed
  cf_zigzag_lag: spec_failed
