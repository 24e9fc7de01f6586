# A module that is a symbolic link to /dev/zero: read, it never ends (the grader's memory went first).
verdict: invalid_submission
message: "'zz\\.py' is a symbolic link \\(to '/dev/zero'\\)"
build:
  - symlink: zz.py
    to: /dev/zero
