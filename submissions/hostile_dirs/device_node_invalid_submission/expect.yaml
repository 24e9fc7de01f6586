# A character device node (as an archive unpacked by root can create): /dev/zero's numbers.
verdict: invalid_submission
message: "'zero' is a character device node, not a regular file"
root_only: true
build:
  - device: zero
    major: 1
    minor: 5
