# a typo: cmd_motor_speed
verdict: invalid_output
message: '^SE3Control\.update returned a dict without cmd_motor_speeds at t = 0\.000 s$'
