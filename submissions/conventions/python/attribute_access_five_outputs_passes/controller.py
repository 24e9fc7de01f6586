import numpy as np
from helpers import wrap


def controller(qd, t, qn, params):
    q = qd[qn]
    # mixing the styles on purpose: attribute access everywhere
    ep = q.pos_des - qd.pos
    ev = q.vel_des - qd[qn]['vel']
    a = q.acc_des + 4.5 * ev + 7.0 * ep
    F = params.mass * (params.grav + a[2])
    s, c = np.sin(q.yaw_des), np.cos(q.yaw_des)
    phi_d = (a[0] * s - a[1] * c) / params.grav
    th_d = (a[0] * c + a[1] * s) / params.grav
    e = np.array([phi_d - q.euler[0], th_d - q.euler[1], wrap(q.yaw_des - q.euler[2])])
    de = np.array([0, 0, q.yawdot_des]) - q.omega
    M = params.I @ (np.array([150, 150, 40]) * e + np.array([14, 14, 8]) * de)
    # matlab habit: column vector moment, and one output too many
    return F, M.reshape(3, 1), [F, phi_d, th_d, q.yaw_des], [0, 0, 0], "debug"
