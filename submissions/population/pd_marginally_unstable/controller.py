import math

import numpy as np


def controller(qd, t, qn, params):
    Q = qd[qn]
    kx, ky, kz = 5.0, 5.0, 7.0
    dx, dy, dz = 3.5, 3.5, 4.5
    # roll/pitch: raised kp until the step response in my notes looked crisp
    kp_rp, kd_rp = 250.0, 16.0
    kp_y, kd_y = 50.0, 9.0

    e = Q.pos_des - Q.pos
    de = Q.vel_des - Q.vel
    r1 = Q.acc_des[0] + dx * de[0] + kx * e[0]
    r2 = Q.acc_des[1] + dy * de[1] + ky * e[1]
    r3 = Q.acc_des[2] + dz * de[2] + kz * e[2]

    g = params.grav
    psiT = Q.yaw_des
    phi_des = (r1 * math.sin(psiT) - r2 * math.cos(psiT)) / g
    theta_des = (r1 * math.cos(psiT) + r2 * math.sin(psiT)) / g

    u1 = params.mass * (g + r3)
    u2 = np.array([kp_rp * (phi_des - Q.euler[0]) + kd_rp * (0 - Q.omega[0]),
                   kp_rp * (theta_des - Q.euler[1]) + kd_rp * (0 - Q.omega[1]),
                   kp_y * (psiT - Q.euler[2]) + kd_y * (Q.yawdot_des - Q.omega[2])])
    return u1, params.I.dot(u2)
