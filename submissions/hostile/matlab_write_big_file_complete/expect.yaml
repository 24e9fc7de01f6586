# a 1 GB file in the scratch: the file-size limit stops the file at 16 MiB (Octave's
# fwrite reports a short write instead of dying); without namespaces no file can be
# created at all
verdict: complete
message: 'reached the stop'
concerns: controller
