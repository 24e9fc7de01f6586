# files in the host's memory: every tmpfs but the scratch is read-only, and the
# scratch has a size (64 MiB), so filling it ends the run
verdict: output_limit
message: 'controller wrote a file past the limit of 16 MiB \(or filled the 64 MiB scratch\) at t = 0\.100 s'
concerns: controller
