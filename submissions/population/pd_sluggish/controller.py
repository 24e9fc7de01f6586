import numpy as np


def controller(qd, t, qn, params):
    # soft gains: the first ones that did not oscillate in the simulator; never retuned
    kp_x = 1.2; kd_x = 1.6
    kp_y = 1.2; kd_y = 1.6
    kp_z = 2.0; kd_z = 2.0
    kp_phi = 60; kd_phi = 6
    kp_theta = 60; kd_theta = 6
    kp_psi = 15; kd_psi = 4

    pos = qd[qn]['pos']; vel = qd[qn]['vel']
    pos_d = qd[qn]['pos_des']; vel_d = qd[qn]['vel_des']; acc_d = qd[qn]['acc_des']
    phi, theta, psi = qd[qn]['euler'][0], qd[qn]['euler'][1], qd[qn]['euler'][2]
    p, q, r = qd[qn]['omega'][0], qd[qn]['omega'][1], qd[qn]['omega'][2]
    psi_d = qd[qn]['yaw_des']

    x_dd = acc_d[0] + kd_x * (vel_d[0] - vel[0]) + kp_x * (pos_d[0] - pos[0])
    y_dd = acc_d[1] + kd_y * (vel_d[1] - vel[1]) + kp_y * (pos_d[1] - pos[1])
    z_dd = acc_d[2] + kd_z * (vel_d[2] - vel[2]) + kp_z * (pos_d[2] - pos[2])

    g = params['gravity']
    phi_d = 1 / g * (x_dd * np.sin(psi_d) - y_dd * np.cos(psi_d))
    theta_d = 1 / g * (x_dd * np.cos(psi_d) + y_dd * np.sin(psi_d))

    F = params['mass'] * (g + z_dd)
    M = np.dot(params['I'], np.array([kp_phi * (phi_d - phi) - kd_phi * p,
                                      kp_theta * (theta_d - theta) - kd_theta * q,
                                      kp_psi * (psi_d - psi) + kd_psi * (qd[qn]['yawdot_des'] - r)]))
    return F, M, [F, phi_d, theta_d, psi_d], [0, 0, 0]
