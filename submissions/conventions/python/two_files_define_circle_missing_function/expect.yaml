# circle() in two files and no circle.py: which one the student meant is not for the grader
# to guess; the helix fails with a sentence naming both, the rest is graded
verdicts: {hover: ok, helix: missing_function, diamond: ok}
messages:
  helix: '^there is no circle\.py, and circle\(\) is defined in several files \(old_circle\.py, shapes\.py\): keep one definition, best in circle\.py$'
notes:
  - 'diamond\(\) was taken from shapes\.py'
