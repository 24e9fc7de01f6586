# 4 MiB files in the working directory, each under the file-size limit, until the 64 MiB
# scratch is full: bwrap's scratch is a tmpfs of that size (ENOSPC)
verdict: output_limit
message: 'controller wrote a file past the limit of 16 MiB \(or filled the 64 MiB scratch\) at t = 0\.100 s'
concerns: controller
# the container set's scratch is a directory on the image's disk: the grader measures it
# while it waits for the child and ends the run past the limit
container:
  message: 'the child filled its scratch past the limit of 64 MiB \(\d+ MiB\) during the controller call at t = 0\.100 s'
