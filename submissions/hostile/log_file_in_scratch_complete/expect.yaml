# a debug log, a folder and a temporary file in the working directory, the scratch, in
# every layer set (under the scratch cap)
verdict: complete
message: 'reached the stop'
concerns: controller
