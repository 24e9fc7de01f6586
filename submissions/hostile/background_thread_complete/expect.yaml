# a non-daemon thread keeps the interpreter from exiting by itself: the kill ends it
verdict: complete
message: 'reached the stop'
concerns: controller
