import math

import numpy as np


def controller(qd, t, qn, params):
    q = qd[qn]
    g = params['grav']

    e_pos = q['pos_des'] - q['pos']
    e_vel = q['vel_des'] - q['vel']
    ax = q['acc_des'][0] + params['kd_xy'] * e_vel[0] + params['kp_xy'] * e_pos[0]
    ay = q['acc_des'][1] + params['kd_xy'] * e_vel[1] + params['kp_xy'] * e_pos[1]
    az = q['acc_des'][2] + params['kd_z'] * e_vel[2] + params['kp_z'] * e_pos[2]

    u1 = params['mass'] * (g + az)

    psi = q['yaw_des']
    phi_c = (ax * math.sin(psi) - ay * math.cos(psi)) / g
    theta_c = (ax * math.cos(psi) + ay * math.sin(psi)) / g

    roll, pitch, yaw = q['euler']
    p, qq, r = q['omega']
    u2 = np.zeros(3)
    u2[0] = params['kp_rp'] * (phi_c - roll) + params['kd_rp'] * (0 - p)
    u2[1] = params['kp_rp'] * (theta_c - pitch) + params['kd_rp'] * (0 - qq)
    u2[2] = params['kp_yaw'] * (psi - yaw) + params['kd_yaw'] * (q['yawdot_des'] - r)
    M = params['I'].dot(u2)

    return u1, M
