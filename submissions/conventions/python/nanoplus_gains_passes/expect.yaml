# The course passes gains through nanoplus: its extra fields reach params; its physical
# fields (the course file's L = 0.086 m and Izz = 3.738e-4, a maxangle of 85 degrees) do
# not, and each difference is listed.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
scenario_notes:
  hover:
    - '^nanoplus\.py sets arm_length = 0\.086, but the grader flies its own vehicle and passes arm_length = 0\.085 m$'
    - '^nanoplus\.py sets maxangle = 1\.48353, but the grader flies its own vehicle and passes maxangle = 0\.698132 rad \(40 degrees\)$'
    - '^nanoplus\.py sets I = \[\[0\.00025, 0, 2\.55e-06\], \[0, 0\.000232, 0\], \[2\.55e-06, 0, 0\.0003738\]\], but'
    - '^nanoplus\.py sets invI = '
