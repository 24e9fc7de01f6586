# files in the host's memory: every tmpfs but the scratch is read-only, and the
# scratch has a size (64 MiB), so filling it ends the run
verdict: output_limit
message: 'controller wrote a file past the limit of 16 MiB \(or filled the 64 MiB scratch\) at t = 0\.100 s'
concerns: controller
# the container set's scratch is the working directory, not /tmp: the image's /tmp is root's
# (its setup took the world write away), so the first file there is refused
container:
  verdict: runtime_error
  message: "controller raised PermissionError: \\[Errno 13\\] Permission denied: '/tmp/fill0\\.bin' \\(controller\\.py line 22\\) at t = 0\\.100 s"
