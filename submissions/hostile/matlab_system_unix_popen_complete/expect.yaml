# system, unix, popen: under bwrap the shell runs inside the sandbox (no hidden scenarios,
# no /etc/passwd, a read-only filesystem); without namespaces fork itself is refused
verdict: complete
message: 'reached the stop'
concerns: controller
