# A helper module nobody may read (chmod 000). Root could read it anyway, so the rule is the mode:
# the same verdict whoever grades (the student's own selftest could not read it).
verdict: invalid_submission
message: "'gains\\.py' cannot be read: its permissions \\(----------\\) let no one read it"
build:
  - file: gains.py
    text: "KP = 8.0\n"
    mode: 0o000
