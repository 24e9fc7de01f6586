# ignores SIGTERM, SIGINT, SIGHUP and then loops: the kill is SIGKILL of the whole namespace
verdict: timeout
message: 'the controller call took more than \d+\.\d+ s at t = 0\.100 s'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
