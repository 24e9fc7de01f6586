# burns 0.2 s of CPU in every call: RLIMIT_CPU (1 s here) ends the child (Octave ignores
# SIGXCPU, so the kernel's SIGKILL at the hard limit does)
verdict: cpu_limit
message: 'the child used more than its CPU-time limit of 1 s during the controller call at t = 0\.0\d\d s'
concerns: controller
limits: {cpu_s: 1.0, controller_call_s: 1.0}
t_final: 20.0
min_time: 19.0
