# Five files of 4.5 MiB, each under the limit for one file, 22.5 MiB together.
verdict: invalid_submission
message: "the submission's files add up to more than 20 MiB \\(the limit, max_total_mb, was reached at 'recordings/run4\\.bin'\\)"
build:
  - files: "recordings/run{i}.bin"
    count: 5
    size: 4718592
