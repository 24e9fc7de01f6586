# 4 MiB files in the working directory, each under the file-size limit, until the 64 MiB
# scratch is full: the grader measures the scratch while it waits for the child and ends
# the run past the limit, in every layer set
verdict: output_limit
message: 'the child filled its scratch past the limit of 64 MiB \(\d+ MiB\) during the controller call at t = 0\.100 s'
concerns: controller
