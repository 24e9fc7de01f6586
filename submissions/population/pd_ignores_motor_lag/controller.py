import math

import numpy as np

# Gains from natural frequency / damping, each loop a 2nd order system (motors assumed perfect,
# handout 3.3 "as a first approximation"):  kp = wn^2, kd = 2 zeta wn
WN_POS, ZETA_POS = 2.5, 0.8
WN_Z, ZETA_Z = 3.0, 0.85
WN_ATT, ZETA_ATT = 20.0, 0.6      # inner loop ~8x faster than the outer one
WN_YAW, ZETA_YAW = 8.0, 0.7

kp_pos = np.array([WN_POS**2, WN_POS**2, WN_Z**2])
kd_pos = np.array([2 * ZETA_POS * WN_POS, 2 * ZETA_POS * WN_POS, 2 * ZETA_Z * WN_Z])
kp_ang = np.array([WN_ATT**2, WN_ATT**2, WN_YAW**2])
kd_ang = np.array([2 * ZETA_ATT * WN_ATT, 2 * ZETA_ATT * WN_ATT, 2 * ZETA_YAW * WN_YAW])


def controller(qd, t, qn, params):
    x = qd[qn]
    g = params['grav']
    acc = x['acc_des'] + kd_pos * (x['vel_des'] - x['vel']) + kp_pos * (x['pos_des'] - x['pos'])
    yaw_d = x['yaw_des']
    phi_d = (acc[0] * math.sin(yaw_d) - acc[1] * math.cos(yaw_d)) / g
    theta_d = (acc[0] * math.cos(yaw_d) + acc[1] * math.sin(yaw_d)) / g
    err = np.array([phi_d, theta_d, yaw_d]) - x['euler']
    err[2] = math.remainder(err[2], 2 * math.pi)
    derr = np.array([0.0, 0.0, x['yawdot_des']]) - x['omega']
    F = params['mass'] * (g + acc[2])
    M = params['I'] @ (kp_ang * err + kd_ang * derr)
    return F, M, [F, phi_d, theta_d, yaw_d], [0.0, 0.0, 0.0]
