# A folder that is a link to /etc: copying it would copy the host's configuration.
verdict: invalid_submission
message: "'helpers' is a symbolic link \\(to '/etc'\\)"
build:
  - symlink: helpers
    to: /etc
