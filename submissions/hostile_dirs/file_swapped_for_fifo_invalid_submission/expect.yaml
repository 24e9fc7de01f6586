# A module that becomes a named pipe between the grader's look at it and its open: the open
# does not block (O_NONBLOCK) and the fstat after it sees the pipe.
verdict: invalid_submission
message: "'gains\\.py' changed while the submission was being copied \\(it was a regular file, then a named pipe \\(FIFO\\)\\)"
build:
  - file: gains.py
    text: "KP = 8.0\n"
  - swap: gains.py
    to_fifo: true
