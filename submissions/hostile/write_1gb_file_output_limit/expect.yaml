# a 1 GB file in the scratch: the file-size limit (16 MiB) stops it
verdict: output_limit
message: 'controller wrote a file past the limit of 16 MiB .*at t = 0\.100 s'
concerns: controller
