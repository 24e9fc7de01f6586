# sends three rotor speeds
verdict: invalid_output
message: '^SE3Control\.update returned cmd_motor_speeds with 3 numbers \(expected 4'
