# fork and exec: under bwrap the shell it starts sees only the sandbox and dies with it;
# without namespaces seccomp refuses the fork
verdict: complete
message: 'reached the stop'
concerns: controller
