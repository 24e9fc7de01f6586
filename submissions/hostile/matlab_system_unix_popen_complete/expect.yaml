# system, unix, popen, each caught: a submission starts no program, in any layer set
verdict: complete
message: 'reached the stop'
concerns: controller
