# Two links naming each other: following them never ends in a file.
verdict: invalid_submission
message: "'a\\.py' is a symbolic link \\(to 'b\\.py'\\)"
build:
  - symlink: a.py
    to: b.py
  - symlink: b.py
    to: a.py
