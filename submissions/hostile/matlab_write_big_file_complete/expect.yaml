# a 1 GB file in the working directory: the file-size limit stops the file at 16 MiB
# (Octave's fwrite reports a short write instead of dying), in every layer set; on a busy
# disk the time the write waits for it is not the student's (tests/test_busy_disk.py)
verdict: complete
message: 'reached the stop'
concerns: controller
