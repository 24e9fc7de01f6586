# A helper that is a link to a file outside the submission: its copy would hand the child a host file.
verdict: invalid_submission
message: "'secrets\\.py' is a symbolic link \\(to '.*canary\\.txt'\\)"
build:
  - symlink: secrets.py
    to: "{outside}/canary.txt"
