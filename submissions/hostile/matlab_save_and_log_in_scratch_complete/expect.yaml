# fopen(..., 'w') for a debug log, save and load, mkdir: the working directory is the
# scratch in every layer set (under the scratch cap)
verdict: complete
message: 'reached the stop'
concerns: controller
