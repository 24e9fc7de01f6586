# /etc holds only ld.so.cache in the sandbox: the host's passwd is not there
verdict: complete
message: 'reached the stop'
concerns: controller
