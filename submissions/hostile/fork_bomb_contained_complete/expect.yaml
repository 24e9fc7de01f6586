# a fork bomb in a child process: stopped by the process limit of the slot's uid;
# the flight goes on, and nothing of it survives the run
verdict: complete
message: 'reached the stop'
concerns: controller
