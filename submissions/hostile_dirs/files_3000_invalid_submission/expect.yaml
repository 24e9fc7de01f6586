# 3,000 small files (say, a dumped log of every tick): more than the grader copies.
verdict: invalid_submission
message: "the submission holds more than 2000 files and directories \\(counted while listing 'ticks'\\), over the limit of 2000 \\(max_files\\)"
build:
  - files: "ticks/t{i:04d}.txt"
    count: 3000
    size: 3
