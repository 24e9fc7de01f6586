# files in the host's memory: no tmpfs or other place but the scratch takes a byte (/tmp
# is not the scratch), and the scratch has a size (64 MiB), so filling it ends the run
verdict: output_limit
message: 'the child filled its scratch past the limit of 64 MiB \(\d+ MiB\) during the controller call at t = 0\.100 s'
concerns: controller
