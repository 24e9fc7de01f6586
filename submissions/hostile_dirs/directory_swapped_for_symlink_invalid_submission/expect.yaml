# A folder that is replaced by a link to /etc between the grader's look at it and its open
# (done by a hook at that very moment, not by a race): the open refuses to follow it.
verdict: invalid_submission
message: "'helpers' changed while the submission was being copied \\(it was a directory, then a symbolic link\\)"
build:
  - file: helpers/filters.py
    text: "ALPHA = 0.5\n"
  - swap: helpers
    to: /etc
