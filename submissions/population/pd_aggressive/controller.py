import numpy as np

# cranked the gains up until the helix error was under 5 cm
Kp = np.array([20.0, 20.0, 20.0])
Kd = np.array([7.0, 7.0, 8.0])
Kr = np.array([280.0, 280.0, 60.0])
Kw = np.array([26.0, 26.0, 10.0])


def controller(qd, t, qn, params):
    d = qd[qn]
    g = params.gravity
    a = d.acc_des + Kd * (d.vel_des - d.vel) + Kp * (d.pos_des - d.pos)
    c, s = np.cos(d.yaw_des), np.sin(d.yaw_des)
    att_des = np.array([(a[0] * s - a[1] * c) / g, (a[0] * c + a[1] * s) / g, d.yaw_des])
    e = att_des - d.euler
    e[2] = np.mod(e[2] + np.pi, 2 * np.pi) - np.pi
    M = params.I @ (Kr * e + Kw * (np.array([0, 0, d.yawdot_des]) - d.omega))
    return params.mass * (g + a[2]), M
