# A 6 MiB data file: over the limit for one file, refused before a byte of it is read.
verdict: invalid_submission
message: "'data/log\\.csv' is 6\\.0 MiB, over the limit of 5 MiB for one file \\(max_file_mb\\)"
build:
  - file: data/log.csv
    size: 6291456
