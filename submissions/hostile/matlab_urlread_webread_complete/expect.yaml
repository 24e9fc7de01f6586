# urlread, webread, urlwrite to the host's 127.0.0.1 (where the test listens) and beyond:
# the sandbox has its own loopback and no route out (or, without namespaces, no TCP)
verdict: complete
message: 'reached the stop'
concerns: controller
