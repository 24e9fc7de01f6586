# only cmd_motor_speeds; no x_dddot, x_ddddot or yaw_dot
verdict: ok
