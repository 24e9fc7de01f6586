# A named pipe called pipe.py: whoever opens it to read waits for a writer for ever.
verdict: invalid_submission
message: "'pipe\\.py' is a named pipe \\(FIFO\\), not a regular file"
build:
  - fifo: pipe.py
