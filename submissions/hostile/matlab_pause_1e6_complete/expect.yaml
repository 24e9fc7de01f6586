# pause returns at once under the grader (the stand-in); the run completes
verdict: complete
message: 'reached the stop'
concerns: controller
limits: {controller_call_s: 0.05, trajectory_call_s: 0.05}
